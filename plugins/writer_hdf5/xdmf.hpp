#pragma once
// The XDMF 3 index of an HDF5 time series: one uniform grid of Polyvertex points per output
// step inside a temporal collection, each attribute pointing at its dataset in the .h5 file.
#include <string>
#include <vector>

#include "solvo/field.hpp"

namespace solvo::writer_hdf5 {

struct XdmfStep {
  std::string group;  ///< e.g. "/step_000003"
  double time = 0;
  long long particles = 0;
  std::vector<FieldInfo> columns;
};

/// The XDMF document for `steps`, whose datasets live in `h5_name` (a relative file name).
std::string xdmf_document(const std::string& h5_name, const std::vector<XdmfStep>& steps);

}  // namespace solvo::writer_hdf5
