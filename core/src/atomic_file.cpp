#include "solvo/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "solvo/error.hpp"

namespace solvo {

std::string plain_file_name(const Parameters& p, const std::string& key) {
  const std::string& name = p.string(key);
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw Error(p.owner() + ": '" + key + "' must be a plain file name, got '" + name + "' (" +
                p.location(key) + ")");
  return name;
}

void replace_file(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw Error("cannot rename '" + from + "' to '" + to + "': " + std::strerror(errno));
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error("cannot write '" + tmp + "': " + std::strerror(errno));
  const bool ok =
      std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() && std::fflush(f) == 0;
  const int err = errno;
  std::fclose(f);
  if (!ok) throw Error("cannot write '" + tmp + "': " + std::strerror(err));
  replace_file(tmp, path);
}

}  // namespace solvo
