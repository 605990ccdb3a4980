#pragma once
// The XDMF 3 index of an HDF5 time series: one uniform grid of Polyvertex points per output
// step inside a temporal collection, each attribute pointing at its dataset in the .h5 file.
// The Polyvertex cells (one per particle, so that ParaView draws the points) take their
// connectivity from the file's /polyvertex dataset (0, 1, 2, ...), shared by all steps.
#include <string>
#include <utility>
#include <vector>

#include "solvo/field.hpp"

namespace solvo::writer_hdf5 {

struct XdmfStep {
  std::string group;  ///< e.g. "/step_000003"
  double time = 0;
  long long particles = 0;
  std::vector<FieldInfo> columns;
};

/// The XDMF document for `steps`, whose datasets live in `h5_name` (a relative file name);
/// `polyvertex` is the length of its /polyvertex dataset, at least every step's particles.
std::string xdmf_document(const std::string& h5_name, const std::vector<XdmfStep>& steps,
                          long long polyvertex);

/// The same with several temporal collections side by side in the domain (the particles, then
/// each block of its own, e.g. bubbles), each named: ParaView opens them as one multiblock.
std::string xdmf_document(
    const std::string& h5_name,
    const std::vector<std::pair<std::string, std::vector<XdmfStep>>>& collections,
    long long polyvertex);

}  // namespace solvo::writer_hdf5
