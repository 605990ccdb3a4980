#pragma once
// Checkpoint files: a run's whole state (solvo/state.hpp) in one HDF5 file,
// <output>/checkpoints/checkpoint_<step>.h5, one dataset per state entry at the entry's key
// (h5py: f["particles/columns/position"]), with the scene and solvo's version as root
// attributes. A checkpoint is written to a temporary name, synced and renamed, so it is
// either complete or absent; the oldest beyond `keep` are removed after a new one is in place.
#include <optional>
#include <string>

#include "solvo/state.hpp"

namespace solvo::app {

/// Writes `state` as the checkpoint of its step into `folder`/checkpoints; returns its path.
/// Keeps the newest `keep` checkpoints (0: all). Throws Error naming the file on failure,
/// leaving the checkpoints before intact.
std::string write_checkpoint(const std::string& folder, const State& state, int keep);
/// The newest complete checkpoint in `folder`/checkpoints, if any.
std::optional<std::string> newest_checkpoint(const std::string& folder);
/// Reads a checkpoint file; an error names the file.
State read_checkpoint(const std::string& path);

}  // namespace solvo::app
