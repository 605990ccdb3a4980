#pragma once
// The XDMF 3 index of an HDF5 time series: one uniform grid of Polyvertex points per output
// step inside a temporal collection per block (the particles, then each block of its own,
// e.g. bubbles; ParaView opens them as one multiblock), each attribute pointing at its
// dataset in the step's file. The Polyvertex cells (one per particle, so that ParaView
// draws the points) take their connectivity from the group's /polyvertex (0, 1, 2, ...).
#include <string>
#include <utility>
#include <vector>

#include "solvo/field.hpp"

namespace solvo::writer_hdf5 {

struct XdmfStep {
  std::string file;   ///< the step's file, relative to the XDMF, e.g. "particles_000003.h5"
  std::string group;  ///< the block's group in it: "/" or "/bubbles"
  double time = 0;
  long long particles = 0;
  std::vector<FieldInfo> columns;
};

/// The XDMF document of the named collections of steps, in order.
std::string xdmf_document(
    const std::vector<std::pair<std::string, std::vector<XdmfStep>>>& collections);

}  // namespace solvo::writer_hdf5
