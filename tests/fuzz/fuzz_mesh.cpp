// Fuzz target: a mesh file (its extension is SOLVO_FUZZ_MESH_EXT, e.g. ".off") through
// load_mesh_shape, the function behind `solvo sample FILE` and `{type: mesh, file: ...}`.
// Every input must end in a shape or a solvo::Error naming the file: an abort, a crash, a
// sanitizer report, an exception of another kind or a hang is a finding.
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "solvo/error.hpp"
#include "solvo/geometry/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      solvo::fuzz::write_input(std::string("mesh") + SOLVO_FUZZ_MESH_EXT, data, size);
  std::vector<std::string> notes;
  try {
    solvo::geometry::load_mesh_shape(path, notes);
  } catch (const solvo::Error& e) {
    if (std::string(e.what()).find(path) == std::string::npos) throw;  // must name the file
  }
  return 0;
}
