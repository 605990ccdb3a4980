// hdf5: an HDF5 file per output step, an index file that links them into one time series,
// and an XDMF index that ParaView opens (also while the run goes on, and after it was killed).
//
// Layout (for h5py users; docs/output.md has more):
//   NAME.h5                the index: attributes scene (text), scene_path, solvo_version,
//                          git_revision, phase_values; /step_000000 ... are external links
//                          to the root groups of the step files, so h5py reads
//                          f["step_000003/position"] as if it were one file
//   NAME_000003.h5         one output step: attributes time [s] (double), step (int64),
//                          particles (int64)
//     /<column>            one dataset per exported column: (N) or (N, 3); attributes
//                          unit, doc. Always includes id (stable) and phase (0 fluid,
//                          1 boundary, 2 solid, 3 bubble, 4 sediment).
//     /polyvertex          (N) int32 0, 1, ..., N - 1: the XDMF's Polyvertex connectivity
//     /<block>             a block of its own (bubbles: OutputBlocks in solvo/host_snapshot.hpp),
//                          laid out as the step; its particles are not in the step's root.
//   NAME.h5 /<block>/step_000003  an external link to NAME_000003.h5:/<block>.
// The XDMF has a temporal grid per block: "particles", then each block by its name.
// Crash safety: every file is written under a temporary name and renamed into place, step
// file first, then the index and the XDMF, which list only completed steps: a run killed at
// any moment (or stopped by a full disk) leaves every step before readable.
#include <hdf5.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "solvo/atomic_file.hpp"
#include "solvo/host_snapshot.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/state.hpp"
#include "xdmf.hpp"

namespace solvo::writer_hdf5 {

namespace {

/// An HDF5 failure as an Error naming the file and, where the system set one, the cause
/// (a full disk: "No space left on device").
void check(herr_t status, const std::string& what, const std::string& file) {
  if (status >= 0) return;
  const int err = errno;
  throw Error("hdf5 writer: " + what + " failed for '" + file + "'" +
              (err ? std::string(": ") + std::strerror(err) : std::string()));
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
      "HDF5 time series (a file per output step, linked by an index file) with an XDMF index "
      "for ParaView";

  static void declare(Schema& s) {
    s.string("file", "particles",
             "file name without extension: writes NAME.h5 (index), NAME_000000.h5, ... (steps) "
             "and NAME.xdmf");
    s.integer("compression", 0, "gzip level of the datasets, 0 (off, fastest) to 9").range(0, 9);
    FieldSelection::declare(s);
  }

  explicit Hdf5Writer(const Parameters& p)
      : name_(plain_file_name(p, "file")),
        compression_(int(p.integer("compression"))),
        fields_(p) {}

  void setup(Simulation& sim) override {
    folder_ = sim.run_info().output_folder;
    scene_ = sim.run_info().scene_text;
    scene_path_ = sim.run_info().scene_path;
    sim.schedule(Stage::output, "hdf5", [this](Simulation& s) { write_step(s); },
                 {{"every exported column"}, {}});
  }

  /// The steps written so far, a line each per block: block, step index, time, particles,
  /// columns (name:type,...), tab-separated.
  void save_state(const Simulation&, State& state) const override {
    std::ostringstream out;
    out.precision(17);
    for (const auto& [block, steps] : series_)
      for (std::size_t i = 0; i < steps.size(); ++i) {
        out << block << '\t' << i << '\t' << steps[i].time << '\t' << steps[i].particles << '\t';
        for (const auto& c : steps[i].columns) out << c.name << ':' << to_string(c.type) << ',';
        out << '\n';
      }
    state.put("steps", std::int64_t(steps_written_));
    state.put_text("series", out.str());
  }

  /// A restart keeps the steps written up to the checkpoint and removes later ones.
  void restore_state(Simulation&, const State& state) override {
    steps_written_ = std::size_t(state.get_one<std::int64_t>("steps"));
    series_.clear();
    std::istringstream in(state.get_text("series"));
    for (std::string line; std::getline(in, line);) {
      std::istringstream cells(line);
      std::string block, index, time, particles, columns;
      std::getline(cells, block, '\t');
      std::getline(cells, index, '\t');
      std::getline(cells, time, '\t');
      std::getline(cells, particles, '\t');
      std::getline(cells, columns, '\t');
      auto& steps = collection(block);
      const std::size_t i = std::stoul(index);
      steps.push_back(XdmfStep{step_file(i), block_group(block), std::strtod(time.c_str(), nullptr),
                               std::stoll(particles), parse_columns(columns)});
    }
    remove_numbered_files(folder_, name_ + "_", ".h5", steps_written_);
    write_indexes();
  }

 private:
  std::string step_file(std::size_t i) const {
    char name[32];
    std::snprintf(name, sizeof name, "_%06zu.h5", i);
    return name_ + name;
  }
  static std::string step_link(std::size_t i) {
    char name[32];
    std::snprintf(name, sizeof name, "step_%06zu", i);
    return name;
  }
  /// The group of a block in a step file: the main one at the root.
  static std::string block_group(const std::string& block) {
    return block == "particles" ? "/" : "/" + block;
  }
  std::vector<XdmfStep>& collection(const std::string& block) {
    for (auto& [name, steps] : series_)
      if (name == block) return steps;
    series_.emplace_back(block, std::vector<XdmfStep>{});
    return series_.back().second;
  }
  static std::vector<FieldInfo> parse_columns(const std::string& line) {
    std::vector<FieldInfo> out;
    std::size_t at = 0;
    while (at < line.size()) {
      const std::size_t end = std::min(line.find(',', at), line.size());
      const std::string item = line.substr(at, end - at);
      const std::size_t colon = item.rfind(':');
      if (colon == std::string::npos) throw Error("hdf5 writer: bad column list in checkpoint");
      FieldInfo f;
      f.name = item.substr(0, colon);
      const std::string type = item.substr(colon + 1);
      f.type = type == "vec3"      ? FieldType::vec3
               : type == "integer" ? FieldType::integer
               : type == "real64"  ? FieldType::real64
                                   : FieldType::scalar;
      out.push_back(f);
      at = end + 1;
    }
    return out;
  }

  /// Creates `path` (truncating), runs fill(file), closes it; on failure removes it and
  /// throws an Error naming it.
  template <class F>
  void write_file(const std::string& path, F&& fill) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the Error says what failed, not HDF5's stack
    errno = 0;
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) {
      const int err = errno;
      std::remove(path.c_str());
      throw Error("hdf5 writer: cannot create '" + path + "'" +
                  (err ? std::string(": ") + std::strerror(err) : std::string()));
    }
    try {
      fill(file);
      check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flushing", path);
    } catch (...) {
      H5Fclose(file);
      std::remove(path.c_str());
      throw;
    }
    if (H5Fclose(file) < 0) {
      std::remove(path.c_str());
      throw Error("hdf5 writer: closing '" + path + "' failed (disk full?)");
    }
  }

  /// One step file: the particles at its root, each block of its own in /<block>.
  void write_step(Simulation& sim) {
    const auto blocks = fields_.snapshot_blocks(sim.particles(), sim.shared<OutputBlocks>());
    const std::size_t index = steps_written_;
    const std::string path = (std::filesystem::path(folder_) / step_file(index)).string();
    std::vector<std::pair<std::string, XdmfStep>> written;
    write_file(path + ".tmp", [&](hid_t file) {
      for (std::size_t k = 0; k < blocks.size(); ++k) {
        const auto& [name, snap] = blocks[k];
        const std::string block = k == 0 ? std::string("particles") : name;
        hid_t group = file;
        if (k > 0) {
          group =
              H5Gcreate2(file, block_group(block).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
          check(group < 0 ? -1 : 0, "creating group " + block_group(block), path);
        }
        XdmfStep step{step_file(index), block_group(block), sim.time(), snap.size, {}};
        write_group(group, snap, sim, step, path);
        if (k > 0) H5Gclose(group);
        written.emplace_back(block, std::move(step));
      }
    });
    replace_file(path + ".tmp", path);
    for (auto& [block, step] : written) collection(block).push_back(std::move(step));
    ++steps_written_;
    write_indexes();
  }

  void write_group(hid_t group, const HostSnapshot& snap, const Simulation& sim, XdmfStep& step,
                   const std::string& path) {
    number_attribute(group, "time", H5T_NATIVE_DOUBLE, sim.time());
    number_attribute(group, "step", H5T_NATIVE_INT64, std::int64_t(sim.step()));
    number_attribute(group, "particles", H5T_NATIVE_INT64, std::int64_t(snap.size));
    for (const HostColumn& c : snap.columns) {
      write_dataset(group, c.info.name, memory_type(c.info.type), c.components(), snap.size,
                    c.bytes.data(), c.info.unit, c.info.doc, path);
      step.columns.push_back(c.info);
    }
    std::vector<std::int32_t> rows(std::size_t(snap.size));
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = std::int32_t(i);
    write_dataset(group, "polyvertex", H5T_NATIVE_INT32, 1, snap.size, rows.data(), "1",
                  "0, 1, 2, ...: the XDMF's Polyvertex connectivity", path);
  }

  void write_dataset(hid_t file, const std::string& name, hid_t type, int components, Index n,
                     const void* data, const std::string& unit, const std::string& text,
                     const std::string& path) {
    const int rank = components == 3 ? 2 : 1;
    const hsize_t dims[2] = {hsize_t(n), 3};
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (compression_ > 0 && n > 0) {
      const hsize_t chunk[2] = {std::min<hsize_t>(hsize_t(n), 65536), 3};
      H5Pset_chunk(dcpl, rank, chunk);
      H5Pset_shuffle(dcpl);
      H5Pset_deflate(dcpl, unsigned(compression_));
    }
    const hid_t set = H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    H5Sclose(space);
    check(set < 0 ? -1 : 0, "creating dataset " + name, path);
    const herr_t written = n > 0 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
    string_attribute(set, "unit", unit);
    string_attribute(set, "doc", text);
    H5Dclose(set);
    check(written, "writing " + name, path);
  }

  /// The index file (links to every step file and block) and the XDMF, each replaced
  /// atomically.
  void write_indexes() {
    const std::string h5 = (std::filesystem::path(folder_) / (name_ + ".h5")).string();
    write_file(h5 + ".tmp", [&](hid_t file) {
      string_attribute(file, "scene", scene_);
      string_attribute(file, "scene_path", scene_path_);
      string_attribute(file, "solvo_version", version());
      string_attribute(file, "git_revision", git_revision());
      string_attribute(file, "phase_values", "0 fluid, 1 boundary, 2 solid, 3 bubble, 4 sediment");
      for (const auto& [block, steps] : series_) {
        std::string prefix = "/";
        if (block != "particles") {
          prefix = "/" + block + "/";
          const hid_t g =
              H5Gcreate2(file, ("/" + block).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
          check(g < 0 ? -1 : 0, "creating group /" + block, h5);
          H5Gclose(g);
        }
        for (std::size_t i = 0; i < steps.size(); ++i)
          check(H5Lcreate_external(steps[i].file.c_str(), steps[i].group.c_str(), file,
                                   (prefix + step_link(i)).c_str(), H5P_DEFAULT, H5P_DEFAULT),
                "linking " + prefix + step_link(i), h5);
      }
    });
    replace_file(h5 + ".tmp", h5);
    write_file_atomically((std::filesystem::path(folder_) / (name_ + ".xdmf")).string(),
                          xdmf_document(series_));
  }

  std::string name_;
  int compression_;
  FieldSelection fields_;
  std::string folder_, scene_, scene_path_;
  std::size_t steps_written_ = 0;
  /// By block ("particles" first, then each block of its own), the steps written.
  std::vector<std::pair<std::string, std::vector<XdmfStep>>> series_;
};

}  // namespace solvo::writer_hdf5

SOLVO_REGISTER_PLUGIN(writer, hdf5, solvo::writer_hdf5::Hdf5Writer)
