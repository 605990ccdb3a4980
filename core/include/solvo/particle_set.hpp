#pragma once
// The particle set: a table of named, typed columns stored as structure of arrays on one
// backend. Every particle has the core columns id (stable across steps), phase (see
// phase.hpp), body (rigid body id, -1 when none), position and velocity; plugins add
// their own. Adding, removing and reordering particles keep every column consistent.
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "solvo/backend.hpp"
#include "solvo/column.hpp"
#include "solvo/error.hpp"
#include "solvo/field.hpp"
#include "solvo/view.hpp"

namespace solvo {

/// Largest number of particles a set may hold (Index is 32 bits).
constexpr std::int64_t max_particles = 2147483647;

class ParticleSet {
 public:
  explicit ParticleSet(Backend& backend);
  ~ParticleSet();
  ParticleSet(const ParticleSet&) = delete;
  ParticleSet& operator=(const ParticleSet&) = delete;

  Backend& backend() const { return *backend_; }
  Index size() const { return size_; }

  /// Adds a column (zero-filled). Adding an existing name with the same type returns the
  /// existing column; with another type it is an error.
  template <class T>
  View<T> add_field(const std::string& name, const std::string& unit, bool exported = true,
                    const std::string& doc = "") {
    return {static_cast<T*>(add_column({name, FieldTypeOf<T>::value, unit, exported, doc})), size_};
  }

  /// The column `name`; an error names the field and lists the existing ones, or names
  /// both types when T does not match.
  template <class T>
  View<T> field(const std::string& name) const {
    return {static_cast<T*>(column_data(name, FieldTypeOf<T>::value)), size_};
  }

  /// The same by typed handle (solvo/column.hpp).
  template <class T>
  View<T> field(Column<T> c) const {
    return field<T>(c.name);
  }
  template <class T>
  View<T> add_field(Column<T> c, const std::string& unit, bool exported = true,
                    const std::string& doc = "") {
    return add_field<T>(c.name, unit, exported, doc);
  }

  bool has_field(const std::string& name) const;
  const FieldInfo& info(const std::string& name) const;
  /// All columns, in the order they were added.
  std::vector<FieldInfo> fields() const;

  /// Appends `count` zero-filled particles with fresh ids and body -1; returns the index
  /// of the first new one.
  Index append(std::int64_t count);
  /// Removes every particle whose flag is non-zero, keeping the order of the others.
  /// `remove_flags` has one entry per particle. Returns the number removed.
  Index remove(View<const std::int32_t> remove_flags);
  /// Permutes every column: new[i] = old[order[i]]. `order` is a permutation of [0, size).
  void reorder(View<const Index> order);

  /// Copies column `name` to the host (for tests, writers and setup).
  template <class T>
  std::vector<T> download(const std::string& name) const {
    std::vector<T> out(static_cast<std::size_t>(size_));
    backend_->copy_to_host(out.data(), column_data(name, FieldTypeOf<T>::value),
                           out.size() * sizeof(T));
    return out;
  }
  template <class T>
  std::vector<T> download(Column<T> c) const {
    return download<T>(c.name);
  }
  /// Copies column `name` to host memory of element_size(type) * size() bytes.
  void download_raw(const std::string& name, void* host_dst) const {
    const FieldInfo& i = info(name);
    backend_->copy_to_host(host_dst, column_data(name, i.type),
                           element_size(i.type) * std::size_t(size_));
  }
  /// Copies host values into column `name` starting at particle `first`.
  template <class T>
  void upload(const std::string& name, const std::vector<T>& values, Index first = 0) {
    check_range(name, first, values.size());
    backend_->copy_from_host(static_cast<T*>(column_data(name, FieldTypeOf<T>::value)) + first,
                             values.data(), values.size() * sizeof(T));
  }

  template <class T>
  void upload(Column<T> c, const std::vector<T>& values, Index first = 0) {
    upload<T>(c.name, values, first);
  }

  /// Copies element_size(type) * size() bytes of host memory into column `name`.
  void upload_raw(const std::string& name, const void* host_src) {
    const FieldInfo& i = info(name);
    backend_->copy_from_host(column_data(name, i.type), host_src,
                             element_size(i.type) * std::size_t(size_));
  }
  /// For restarts: makes the set hold `count` particles (contents unspecified until every
  /// column is uploaded) and the next appended particle get id `next_id`.
  void restore_layout(Index count, std::int32_t next_id);

  /// The first particle whose Vec3 column `name` is not finite, or size() when none is.
  Index first_non_finite(const std::string& name) const;

  /// The id the next appended particle gets.
  std::int32_t next_id() const { return next_id_; }

  /// Changes whenever particles are appended, removed, reordered or restored: particle
  /// indices taken before (a neighbour grid's cells, a neighbour list) no longer hold.
  std::uint64_t layout() const { return layout_; }

 private:
  struct Column;
  void* add_column(const FieldInfo& info);
  void* column_data(const std::string& name, FieldType type) const;
  const Column& find(const std::string& name) const;
  void reserve(Index capacity);
  void check_range(const std::string& name, Index first, std::size_t count) const;
  /// Moves `count` gathered elements of every column into place (order has `count` entries).
  void gather_all(View<const Index> order, Index count);

  Backend* backend_;
  Index size_ = 0;
  Index capacity_ = 0;
  std::int32_t next_id_ = 0;
  std::uint64_t layout_ = 0;
  std::vector<std::unique_ptr<Column>> columns_;
  std::map<std::string, Column*> by_name_;
  struct Spare;
  struct SparePool;
  std::map<std::size_t, std::unique_ptr<SparePool>> spares_;  // by element size, for reorder
  std::unique_ptr<Spare> index_scratch_;
};

}  // namespace solvo
