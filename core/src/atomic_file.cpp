#include "solvo/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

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

int remove_numbered_files(const std::string& folder, const std::string& prefix,
                          const std::string& extension, unsigned long long first) {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string f = e.path().filename().string();
    if (f.size() <= prefix.size() + extension.size() || f.rfind(prefix, 0) != 0 ||
        f.compare(f.size() - extension.size(), extension.size(), extension) != 0)
      continue;
    const std::string digits = f.substr(prefix.size(), f.size() - prefix.size() - extension.size());
    if (digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (std::stoull(digits) >= first && fs::remove(e.path(), ec)) ++removed;
  }
  return removed;
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error("cannot write '" + tmp + "': " + std::strerror(errno));
  bool ok =
      std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() && std::fflush(f) == 0;
  int err = errno;
  // A full disk may only show when the file is closed.
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw Error("cannot write '" + tmp + "': " + std::strerror(err));
  }
  replace_file(tmp, path);
}

}  // namespace solvo
