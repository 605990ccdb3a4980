#pragma once
// A folder under the system's temporary directory that is removed, with what it holds, when
// the object goes (--explain's writers, solvo bench fluid's runs).
#include <stdlib.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "solvo/error.hpp"

namespace solvo::app {

class TemporaryFolder {
 public:
  /// `prefix` names the folder ("solvo-explain" gives /tmp/solvo-explain-XXXXXX); `what` the
  /// caller in the error when it cannot be made.
  TemporaryFolder(const std::string& prefix, const std::string& what) {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (!mkdtemp(pattern.data())) throw Error(what + ": cannot create a temporary folder");
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace solvo::app
