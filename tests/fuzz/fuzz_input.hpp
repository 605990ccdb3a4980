#pragma once
// Shared by the fuzz targets: each input is written to a file in a private temporary folder,
// because solvo's loaders read files (and name them in their errors), as a user's would be.
#include <cstddef>
#include <cstdint>
#include <string>

namespace solvo::fuzz {

/// A folder of this process's own, made once, e.g. /tmp/solvo-fuzz-AbC123.
const std::string& scratch_folder();

/// Writes `size` bytes to scratch_folder()/name and returns the path.
std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size);

}  // namespace solvo::fuzz
