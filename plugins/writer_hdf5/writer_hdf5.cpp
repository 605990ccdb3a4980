// hdf5: one HDF5 file per run with one group per output step, plus an XDMF index beside it
// that ParaView opens (also while the run goes on, and after the run was killed).
//
// Layout (for h5py users; docs/output.md has more):
//   /                      attributes: scene (text), scene_path, solvo_version, git_revision
//   /polyvertex            (M) int32 0, 1, ..., M - 1, M the most particles of any step: the
//                          connectivity of the XDMF's Polyvertex cells (grown as needed)
//   /step_000000 ...       attributes: time [s] (double), step (int64), particles (int64)
//     /<column>            one dataset per exported column: (N) or (N, 3); attributes
//                          unit, doc. Always includes id (stable) and phase (0 fluid,
//                          1 boundary, 2 solid, 3 bubble).
//   /<block>/step_000000 ...  a block of its own (bubbles: OutputBlocks in
//                          solvo/host_snapshot.hpp), laid out as a step; its particles are
//                          not in /step_N. The XDMF has one temporal grid per block.
// Crash safety: the metadata cache keeps dirty metadata in memory between steps
// (evictions off) and each step ends with H5Fflush, so the file on disk only changes
// during the flush; the XDMF is rewritten (temporary file + rename) after the flush and
// lists only completed steps.
#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "solvo/atomic_file.hpp"
#include "solvo/host_snapshot.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "xdmf.hpp"

namespace solvo::writer_hdf5 {

namespace {

void check(herr_t status, const std::string& what, const std::string& file) {
  if (status < 0) throw Error("hdf5 writer: " + what + " failed for '" + file + "'");
}

void string_attribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(1, value.size()));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, value.empty() ? "" : value.data());
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

template <class T>
void number_attribute(hid_t object, const char* name, hid_t type, T value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, &value);
  H5Aclose(attr);
  H5Sclose(space);
}

hid_t memory_type(FieldType t) {
  switch (t) {
    case FieldType::scalar:
    case FieldType::vec3:
      return sizeof(Real) == 4 ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE;
    case FieldType::integer:
      return H5T_NATIVE_INT32;
    case FieldType::real64:
      return H5T_NATIVE_DOUBLE;
  }
  return H5T_NATIVE_FLOAT;
}

}  // namespace

class Hdf5Writer final : public Plugin {
 public:
  static constexpr const char* doc =
      "HDF5 time series (one group per output step) with an XDMF index for ParaView";

  static void declare(Schema& s) {
    s.string("file", "particles", "file name without extension: writes NAME.h5 and NAME.xdmf");
    s.integer("compression", 0, "gzip level of the datasets, 0 (off, fastest) to 9").range(0, 9);
    FieldSelection::declare(s);
  }

  explicit Hdf5Writer(const Parameters& p)
      : name_(plain_file_name(p, "file")),
        compression_(int(p.integer("compression"))),
        fields_(p) {}

  ~Hdf5Writer() override { close(); }

  void setup(Simulation& sim) override {
    const std::filesystem::path folder(sim.run_info().output_folder);
    h5_path_ = (folder / (name_ + ".h5")).string();
    xdmf_path_ = (folder / (name_ + ".xdmf")).string();
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5AC_cache_config_t config;
    config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
    H5Pget_mdc_config(fapl, &config);
    config.evictions_enabled = false;
    config.incr_mode = H5C_incr__off;
    config.flash_incr_mode = H5C_flash_incr__off;
    config.decr_mode = H5C_decr__off;
    H5Pset_mdc_config(fapl, &config);
    file_ = H5Fcreate(h5_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (file_ < 0) throw Error("hdf5 writer: cannot create '" + h5_path_ + "'");
    string_attribute(file_, "scene", sim.run_info().scene_text);
    string_attribute(file_, "scene_path", sim.run_info().scene_path);
    string_attribute(file_, "solvo_version", version());
    string_attribute(file_, "git_revision", git_revision());
    string_attribute(file_, "phase_values", "0 fluid, 1 boundary, 2 solid, 3 bubble");
    sim.schedule(Stage::output, "hdf5", [this](Simulation& s) { write_step(s); },
                 {{"every exported column"}, {}});
  }

  void finish(Simulation&) override { close(); }

 private:
  void write_step(Simulation& sim) {
    const auto blocks = fields_.snapshot_blocks(sim.particles(), sim.shared<OutputBlocks>());
    hsize_t largest = 0;
    for (const auto& [name, snap] : blocks) largest = std::max(largest, hsize_t(snap.size));
    grow_polyvertex(largest);
    char step_name[32];
    std::snprintf(step_name, sizeof step_name, "step_%06zu",
                  steps_.empty() ? 0 : steps_[0].second.size());
    if (steps_.size() < blocks.size()) steps_.resize(blocks.size());
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const auto& [name, snap] = blocks[k];
      // The particles in /step_N, a block of its own in /<block>/step_N.
      std::string group_name = "/" + std::string(step_name);
      if (k > 0) {
        const std::string parent = "/" + name;
        if (H5Lexists(file_, parent.c_str(), H5P_DEFAULT) <= 0) {
          const hid_t g = H5Gcreate2(file_, parent.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
          if (g < 0) throw Error("hdf5 writer: cannot create group " + parent);
          H5Gclose(g);
        }
        group_name = parent + group_name;
      }
      steps_[k].first = name;
      steps_[k].second.push_back(write_group(group_name, snap, sim));
    }
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flushing", h5_path_);
    write_file_atomically(xdmf_path_,
                          xdmf_document(std::filesystem::path(h5_path_).filename().string(), steps_,
                                        (long long)polyvertex_size_));
  }

  XdmfStep write_group(const std::string& group_name, const HostSnapshot& snap,
                       const Simulation& sim) {
    const hid_t group =
        H5Gcreate2(file_, group_name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (group < 0) throw Error("hdf5 writer: cannot create group " + group_name);
    number_attribute(group, "time", H5T_NATIVE_DOUBLE, sim.time());
    number_attribute(group, "step", H5T_NATIVE_INT64, std::int64_t(sim.step()));
    number_attribute(group, "particles", H5T_NATIVE_INT64, std::int64_t(snap.size));
    XdmfStep step{group_name, sim.time(), snap.size, {}};
    for (const HostColumn& c : snap.columns) {
      const int rank = c.components() == 3 ? 2 : 1;
      const hsize_t dims[2] = {hsize_t(snap.size), 3};
      const hid_t space = H5Screate_simple(rank, dims, nullptr);
      const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
      if (compression_ > 0 && snap.size > 0) {
        const hsize_t chunk[2] = {std::min<hsize_t>(hsize_t(snap.size), 65536), 3};
        H5Pset_chunk(dcpl, rank, chunk);
        H5Pset_shuffle(dcpl);
        H5Pset_deflate(dcpl, unsigned(compression_));
      }
      const hid_t type = memory_type(c.info.type);
      const hid_t set =
          H5Dcreate2(group, c.info.name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
      check(set < 0 ? -1 : 0, "creating dataset " + c.info.name, h5_path_);
      if (snap.size > 0)
        check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.bytes.data()),
              "writing " + c.info.name, h5_path_);
      string_attribute(set, "unit", c.info.unit);
      string_attribute(set, "doc", c.info.doc);
      H5Dclose(set);
      H5Pclose(dcpl);
      H5Sclose(space);
      step.columns.push_back(c.info);
    }
    H5Gclose(group);
    return step;
  }

  /// Extends /polyvertex (chunked, unlimited) to 0, 1, ..., n - 1 if it is shorter.
  void grow_polyvertex(hsize_t n) {
    if (n <= polyvertex_size_) return;
    if (polyvertex_ < 0) {
      const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 65536;
      const hid_t space = H5Screate_simple(1, &zero, &unlimited);
      const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
      H5Pset_chunk(dcpl, 1, &chunk);
      polyvertex_ =
          H5Dcreate2(file_, "polyvertex", H5T_NATIVE_INT32, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
      H5Pclose(dcpl);
      H5Sclose(space);
      check(polyvertex_ < 0 ? -1 : 0, "creating dataset polyvertex", h5_path_);
      string_attribute(polyvertex_, "unit", "1");
      string_attribute(polyvertex_, "doc", "0, 1, 2, ...: the XDMF's Polyvertex connectivity");
    }
    check(H5Dset_extent(polyvertex_, &n), "extending polyvertex", h5_path_);
    std::vector<std::int32_t> rows(n - polyvertex_size_);
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = std::int32_t(polyvertex_size_ + i);
    const hsize_t count = rows.size();
    const hid_t file_space = H5Dget_space(polyvertex_);
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &polyvertex_size_, nullptr, &count, nullptr);
    const hid_t memory_space = H5Screate_simple(1, &count, nullptr);
    check(
        H5Dwrite(polyvertex_, H5T_NATIVE_INT32, memory_space, file_space, H5P_DEFAULT, rows.data()),
        "writing polyvertex", h5_path_);
    H5Sclose(memory_space);
    H5Sclose(file_space);
    polyvertex_size_ = n;
  }

  void close() {
    if (polyvertex_ >= 0) H5Dclose(polyvertex_);
    polyvertex_ = -1;
    if (file_ >= 0) H5Fclose(file_);
    file_ = -1;
  }

  std::string name_;
  int compression_;
  FieldSelection fields_;
  std::string h5_path_, xdmf_path_;
  hid_t file_ = -1;
  hid_t polyvertex_ = -1;
  hsize_t polyvertex_size_ = 0;
  /// Per block (the particles first): its name and its steps written so far.
  std::vector<std::pair<std::string, std::vector<XdmfStep>>> steps_;
};

}  // namespace solvo::writer_hdf5

SOLVO_REGISTER_PLUGIN(writer, hdf5, solvo::writer_hdf5::Hdf5Writer)
