#include "checkpoint.hpp"

#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "solvo/atomic_file.hpp"
#include "solvo/simulation.hpp"

namespace fs = std::filesystem;

namespace solvo::app {

namespace {

hid_t memory_type(StateType t) {
  switch (t) {
    case StateType::f32:
      return H5T_NATIVE_FLOAT;
    case StateType::f64:
      return H5T_NATIVE_DOUBLE;
    case StateType::i32:
      return H5T_NATIVE_INT32;
    case StateType::i64:
      return H5T_NATIVE_INT64;
    case StateType::u8:
    case StateType::text:
      return H5T_NATIVE_UINT8;
  }
  return H5T_NATIVE_UINT8;
}

/// Closes an HDF5 handle when it goes out of scope.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

/// An Error naming the file and, where the system set one, the cause (a full disk).
void fail(const std::string& what, const std::string& file) {
  const int err = errno;
  throw Error("checkpoint: " + what + " failed for '" + file + "'" +
              (err ? std::string(": ") + std::strerror(err) : std::string()));
}

void text_attribute(hid_t object, const char* name, const std::string& value) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, std::max<std::size_t>(1, value.size()));
  H5Tset_strpad(type.id, H5T_STR_NULLPAD);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate2(object, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  H5Awrite(attr.id, type.id, value.empty() ? "" : value.data());
}

void write_entries(const std::string& path, const State& state) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // fail() says what failed, not HDF5's stack
  errno = 0;
  Handle file{H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) fail("creating the file", path);
  text_attribute(file.id, "solvo_version", version());
  text_attribute(file.id, "git_revision", git_revision());
  if (state.has("run/scene")) text_attribute(file.id, "scene", state.get_text("run/scene"));
  Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  for (const auto& [key, e] : state.entries()) {
    const int rank = e.components == 3 ? 2 : 1;
    const hsize_t dims[2] = {hsize_t(e.count), 3};
    Handle space{H5Screate_simple(rank, dims, nullptr), H5Sclose};
    const hid_t type = memory_type(e.type);
    Handle set{H5Dcreate2(file.id, key.c_str(), type, space.id, lcpl.id, H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose};
    if (set.id < 0) fail("creating dataset " + key, path);
    if (e.count > 0 && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, e.bytes.data()) < 0)
      fail("writing " + key, path);
    if (e.type == StateType::text) text_attribute(set.id, "solvo_type", "text");
  }
  if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0) fail("flushing", path);
  const hid_t id = file.id;
  file.id = -1;
  if (H5Fclose(id) < 0) fail("closing", path);
}

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    fail("syncing", path);
  }
  ::close(fd);
}

/// Checkpoint files in `dir`, oldest first (by the step in their name).
std::vector<fs::path> checkpoints_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".h5") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());  // zero-padded steps sort as numbers
  return out;
}

StateType state_type(hid_t type, const std::string& key, const std::string& file) {
  const H5T_class_t cls = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  if (cls == H5T_FLOAT && size == 4) return StateType::f32;
  if (cls == H5T_FLOAT && size == 8) return StateType::f64;
  if (cls == H5T_INTEGER && size == 4) return StateType::i32;
  if (cls == H5T_INTEGER && size == 8) return StateType::i64;
  if (cls == H5T_INTEGER && size == 1) return StateType::u8;
  throw Error("checkpoint: '" + file + "': dataset " + key + " has a type solvo does not write");
}

struct Reader {
  State* state;
  std::string file;
};

herr_t read_one(hid_t root, const char* name, const H5O_info_t* info, void* data) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  auto& r = *static_cast<Reader*>(data);
  const std::string key = name;
  Handle set{H5Dopen2(root, name, H5P_DEFAULT), H5Dclose};
  Handle type{H5Dget_type(set.id), H5Tclose};
  Handle space{H5Dget_space(set.id), H5Sclose};
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank < 1 || rank > 2) throw Error("checkpoint: '" + r.file + "': bad dataset " + key);
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  StateEntry e;
  e.type = state_type(type.id, key, r.file);
  e.count = dims[0];
  e.components = rank == 2 ? int(dims[1]) : 1;
  if (H5Aexists(set.id, "solvo_type") > 0) e.type = StateType::text;
  const hid_t mem = memory_type(e.type);
  e.bytes.resize(std::size_t(e.count) * std::size_t(e.components) * H5Tget_size(mem));
  if (e.count > 0 && H5Dread(set.id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, e.bytes.data()) < 0)
    throw Error("checkpoint: '" + r.file + "': cannot read " + key);
  r.state->put_entry(key, std::move(e));
  return 0;
}

}  // namespace

std::string write_checkpoint(const std::string& folder, const State& state, int keep) {
  const fs::path dir = fs::path(folder) / "checkpoints";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("checkpoint: cannot create '" + dir.string() + "': " + ec.message());
  char name[48];
  std::snprintf(name, sizeof name, "checkpoint_%012lld.h5",
                (long long)state.get_one<std::int64_t>("simulation/step"));
  const std::string path = (dir / name).string();
  const std::string tmp = path + ".tmp";
  try {
    write_entries(tmp, state);
    sync_file(tmp);
    replace_file(tmp, path);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  if (keep > 0) {
    auto all = checkpoints_in(dir);
    for (std::size_t i = 0; i + std::size_t(keep) < all.size(); ++i) fs::remove(all[i], ec);
  }
  return path;
}

std::optional<std::string> newest_checkpoint(const std::string& folder) {
  auto all = checkpoints_in(fs::path(folder) / "checkpoints");
  if (all.empty()) return std::nullopt;
  return all.back().string();
}

State read_checkpoint(const std::string& path) {
  H5E_auto2_t old_func = nullptr;
  void* old_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // solvo names the error itself
  struct Restore {
    H5E_auto2_t f;
    void* d;
    ~Restore() { H5Eset_auto2(H5E_DEFAULT, f, d); }
  } restore{old_func, old_data};
  Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw Error("checkpoint: cannot open '" + path + "' as an HDF5 file");
  State state;
  Reader reader{&state, path};
  if (H5Ovisit(file.id, H5_INDEX_NAME, H5_ITER_NATIVE, read_one, &reader) < 0)
    throw Error("checkpoint: cannot read '" + path + "'");
  return state;
}

}  // namespace solvo::app
