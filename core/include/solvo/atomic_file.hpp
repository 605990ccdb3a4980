#pragma once
// Writing a file so that readers never see half of it: write "<path>.tmp", flush, then
// rename over <path> (atomic on POSIX file systems).
#include <string>

namespace solvo {

/// Writes `contents` to `path` atomically; throws Error naming the file on failure.
void write_file_atomically(const std::string& path, const std::string& contents);
/// Renames `from` over `to` atomically; throws Error naming both on failure.
void replace_file(const std::string& from, const std::string& to);

}  // namespace solvo
