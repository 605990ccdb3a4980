#pragma once
// The XDMF 3 index of an HDF5 time series: one uniform grid of Polyvertex points per output
// step inside a temporal collection, each attribute pointing at its dataset in the .h5 file.
// The Polyvertex cells (one per particle, so that ParaView draws the points) take their
// connectivity from each step file's /polyvertex dataset (0, 1, 2, ...).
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

/// The XDMF document for `steps`, step i's datasets at the root of file `files[i]` (a name
/// relative to the XDMF file), with a /polyvertex dataset of its particle count.
std::string xdmf_document(const std::vector<std::string>& files,
                          const std::vector<XdmfStep>& steps);

}  // namespace solvo::writer_hdf5
