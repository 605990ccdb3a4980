#pragma once
// Writing a file so that readers never see half of it: write "<path>.tmp", flush, then
// rename over <path> (atomic on POSIX file systems).
#include <string>

#include "solvo/parameters.hpp"

namespace solvo {

/// The value of string parameter `key` as a plain file name (no folder, not empty), for
/// writers that put their files in the run's output folder; an error names the key.
std::string plain_file_name(const Parameters& p, const std::string& key);

/// Writes `contents` to `path` atomically; throws Error naming the file on failure.
void write_file_atomically(const std::string& path, const std::string& contents);
/// Renames `from` over `to` atomically; throws Error naming both on failure.
void replace_file(const std::string& from, const std::string& to);
/// Removes the files `<folder>/<prefix><digits><extension>` whose number is at least `first`
/// (a writer's steps past a restart's checkpoint); returns how many it removed.
int remove_numbered_files(const std::string& folder, const std::string& prefix,
                          const std::string& extension, unsigned long long first);

}  // namespace solvo
