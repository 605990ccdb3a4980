#include "solvo/particle_set.hpp"

#include <algorithm>
#include <sstream>

#include "particle_set_kernels.hpp"
#include "solvo/buffer.hpp"
#include "solvo/columns.hpp"

namespace solvo {

struct ParticleSet::Column {
  FieldInfo info;
  RawBuffer storage;
};

struct ParticleSet::Spare {
  RawBuffer storage;
};

/// Storage of one element size that a reorder gathers into; swapped into a column, the
/// column's old storage comes back in its place.
struct ParticleSet::SparePool {
  std::vector<RawBuffer> free;
};

const char* to_string(FieldType type) {
  switch (type) {
    case FieldType::scalar:
      return "scalar";
    case FieldType::vec3:
      return "vec3";
    case FieldType::integer:
      return "integer";
    case FieldType::real64:
      return "real64";
  }
  return "?";
}

std::size_t element_size(FieldType type) {
  switch (type) {
    case FieldType::scalar:
      return sizeof(Real);
    case FieldType::vec3:
      return sizeof(Vec3);
    case FieldType::integer:
      return sizeof(std::int32_t);
    case FieldType::real64:
      return sizeof(double);
  }
  return 0;
}

ParticleSet::ParticleSet(Backend& backend) : backend_(&backend) {
  add_field(columns::id, "1", true, "stable particle id, unique within a run");
  add_field(columns::phase, "1", true, "0 fluid, 1 boundary (wall), 2 solid, 3 bubble, 4 sediment");
  add_field(columns::body, "1", true, "rigid body id of a solid particle, -1 if none");
  add_field(columns::position, "m", true, "particle position");
  add_field(columns::velocity, "m/s", true, "particle velocity");
}

ParticleSet::~ParticleSet() = default;

void* ParticleSet::add_column(const FieldInfo& info) {
  if (info.name.empty()) throw Error("particle set: a field needs a name");
  if (auto it = by_name_.find(info.name); it != by_name_.end()) {
    if (it->second->info.type != info.type)
      throw Error("particle set: field '" + info.name + "' already exists as " +
                  to_string(it->second->info.type) + ", cannot add it as " + to_string(info.type));
    return it->second->storage.data();
  }
  auto column = std::make_unique<Column>();
  column->info = info;
  const std::size_t bytes = std::size_t(capacity_) * element_size(info.type);
  column->storage = RawBuffer(*backend_, bytes);
  backend_->fill_zero(column->storage.data(), std::size_t(size_) * element_size(info.type));
  by_name_[info.name] = column.get();
  columns_.push_back(std::move(column));
  return columns_.back()->storage.data();
}

const ParticleSet::Column& ParticleSet::find(const std::string& name) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) {
    std::ostringstream msg;
    msg << "particle set: no field '" << name << "'; fields are:";
    for (const auto& c : columns_) msg << ' ' << c->info.name;
    throw Error(msg.str());
  }
  return *it->second;
}

void* ParticleSet::column_data(const std::string& name, FieldType type) const {
  const Column& c = find(name);
  if (c.info.type != type)
    throw Error("particle set: field '" + name + "' holds " + to_string(c.info.type) +
                " values, asked for " + to_string(type));
  return c.storage.data();
}

bool ParticleSet::has_field(const std::string& name) const {
  return by_name_.count(name) > 0;
}

const FieldInfo& ParticleSet::info(const std::string& name) const {
  return find(name).info;
}

std::vector<FieldInfo> ParticleSet::fields() const {
  std::vector<FieldInfo> out;
  for (const auto& c : columns_) out.push_back(c->info);
  return out;
}

void ParticleSet::check_range(const std::string& name, Index first, std::size_t count) const {
  if (first < 0 || std::int64_t(first) + std::int64_t(count) > size_)
    throw Error("particle set: writing " + std::to_string(count) + " values of '" + name + "' at " +
                std::to_string(first) + " exceeds the " + std::to_string(size_) + " particles");
}

void ParticleSet::reserve(Index capacity) {
  if (capacity <= capacity_) return;
  for (auto& c : columns_) {
    const std::size_t elem = element_size(c->info.type);
    RawBuffer grown(*backend_, std::size_t(capacity) * elem);
    backend_->copy(grown.data(), c->storage.data(), std::size_t(size_) * elem);
    c->storage = std::move(grown);
  }
  capacity_ = capacity;
}

Index ParticleSet::append(std::int64_t count) {
  if (count < 0 || count > max_particles - size_)
    throw Error("particle set: cannot append " + std::to_string(count) + " particles to " +
                std::to_string(size_) + " (the total must lie in [0, " +
                std::to_string(max_particles) + "])");
  if (std::int64_t(next_id_) + count > max_particles)
    throw Error("particle set: particle ids exhausted");
  const Index first = size_;
  const Index n = Index(count);
  if (n > 0) ++layout_;
  if (first + n > capacity_) {
    // An eighth more, or what is asked where that is more: a scene's few large appends
    // (fluid, then walls) leave no slack (doubling left 45 % of the 1M dam break's columns
    // unused), while a few particles a step (bubbles) still reallocate only now and then.
    const std::int64_t grown = std::max<std::int64_t>(1024, capacity_ + capacity_ / 8);
    reserve(Index(std::min<std::int64_t>(max_particles, std::max<std::int64_t>(grown, first + n))));
  }
  size_ = first + n;
  for (auto& c : columns_) {
    const std::size_t elem = element_size(c->info.type);
    backend_->fill_zero(static_cast<char*>(c->storage.data()) + std::size_t(first) * elem,
                        std::size_t(n) * elem);
  }
  SOLVO_RUN_KERNEL(*backend_, fill_sequence, View<std::int32_t>{field(columns::id).data + first, n},
                   next_id_);
  SOLVO_RUN_KERNEL(*backend_, fill_value, View<std::int32_t>{field(columns::body).data + first, n},
                   -1);
  next_id_ += n;
  return first;
}

void ParticleSet::gather_all(View<const Index> order, Index count) {
  const View<const Index> o{order.data, count};
  // Columns go in groups, one launch each, every column into a spare of its element size
  // from the pool; after the launch the column's old storage goes back to the pool, so the
  // spares hold no more than one group. OpenMP: a column at a time, the next column of that
  // size gathering into the storage just read, still in cache. CUDA, where a launch costs
  // about as much as gathering a column of 100k particles and a grid build reorders every
  // column every step: up to ColumnGather::capacity columns and kGpuGroupBytes a launch
  // (fewer where columns x particles would overflow an Index): at 100k particles every
  // column in one launch, at 10M one column a launch, with spares of about one column.
  constexpr std::size_t kGpuGroupBytes = std::size_t(32) << 20;
  const bool gpu = backend_->kind() == BackendKind::cuda;
  const std::size_t group_bytes = gpu ? kGpuGroupBytes : 0;
  const int per_launch =
      gpu ? int(std::min<std::int64_t>(
                ColumnGather::capacity,
                std::max<std::int64_t>(1, std::int64_t(0x7fffffff) / std::max<Index>(count, 1))))
          : 1;
  ColumnGather g;
  std::size_t bytes = 0;
  struct Member {
    Column* column;
    std::size_t elem;
    RawBuffer spare;
  };
  std::vector<Member> members;
  const auto flush = [&] {
    if (g.count == 1)
      SOLVO_RUN_KERNEL(*backend_, gather_words, g.src[0], g.dst[0], o, g.words[0]);
    else if (g.count > 1)
      SOLVO_RUN_KERNEL(*backend_, gather_columns, g, o);
    for (auto& m : members) {
      m.column->storage.swap(m.spare);
      spares_[m.elem]->free.push_back(std::move(m.spare));
    }
    members.clear();
    g.count = 0;
    bytes = 0;
  };
  for (auto& c : columns_) {
    const std::size_t elem = element_size(c->info.type);
    const std::size_t column_bytes = std::size_t(count) * elem;
    if (g.count == per_launch || (g.count > 0 && bytes + column_bytes > group_bytes)) flush();
    auto& pool = spares_[elem];
    if (!pool) pool = std::make_unique<SparePool>();
    RawBuffer spare;
    if (!pool->free.empty()) {
      spare = std::move(pool->free.back());
      pool->free.pop_back();
    }
    spare.ensure(*backend_, std::size_t(capacity_) * elem);
    g.src[g.count] = static_cast<const std::uint32_t*>(c->storage.data());
    g.dst[g.count] = static_cast<std::uint32_t*>(spare.data());
    g.words[g.count] = int(elem / 4);
    ++g.count;
    bytes += column_bytes;
    members.push_back({c.get(), elem, std::move(spare)});
  }
  flush();
}

void ParticleSet::reorder(View<const Index> order) {
  if (order.size != size_)
    throw Error("particle set: reorder needs " + std::to_string(size_) + " indices, got " +
                std::to_string(order.size));
  if (size_ == 0) return;
  gather_all(order, size_);
  ++layout_;
}

Index ParticleSet::remove(View<const std::int32_t> remove_flags) {
  if (remove_flags.size != size_)
    throw Error("particle set: remove needs " + std::to_string(size_) + " flags, got " +
                std::to_string(remove_flags.size));
  if (size_ == 0) return 0;
  if (!index_scratch_) index_scratch_ = std::make_unique<Spare>();
  index_scratch_->storage.ensure(*backend_, 2 * std::size_t(size_) * sizeof(Index));
  Index* order = static_cast<Index*>(index_scratch_->storage.data());
  Index* scan = order + size_;
  const Index kept = SOLVO_RUN_KERNEL(*backend_, compaction_order, remove_flags, order, scan);
  const Index removed = size_ - kept;
  if (removed > 0) {
    gather_all(View<const Index>{order, kept}, kept);
    size_ = kept;
    ++layout_;
  }
  return removed;
}

void ParticleSet::restore_layout(Index count, std::int32_t next_id) {
  if (count < 0 || next_id < 0)
    throw Error("particle set: cannot restore " + std::to_string(count) + " particles");
  if (count > capacity_) reserve(count);
  size_ = count;
  next_id_ = next_id;
  ++layout_;
}

Index ParticleSet::first_non_finite(const std::string& name) const {
  return SOLVO_RUN_KERNEL(*backend_, first_non_finite_vec3, View<const Vec3>(field<Vec3>(name)));
}

}  // namespace solvo
