#include "solvo/vec3.hpp"

#include <sstream>

namespace solvo {

std::string to_string(Vec3 v) {
  std::ostringstream s;
  s << '[' << v.x << ", " << v.y << ", " << v.z << ']';
  return s.str();
}

}  // namespace solvo
