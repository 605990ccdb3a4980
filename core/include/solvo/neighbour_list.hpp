#pragma once
// A neighbour list: the neighbours that one pass over the grid found for each particle, kept
// for the passes after it (the fluid's density pass records them, its force pass and surface
// tension read them: one scan of the grid's stencil instead of three). With cells of h / 2
// the stencil holds about 3.7 candidates per neighbour; the list holds the neighbours alone,
// in the order the scan met them, so a pass over the list makes the same sums as one over
// the grid. It is recorded after each grid build to the grid's list radius, h + skin
// (GridView::list_radius2), and read, each pair tested against h, until the next build: with
// no skin within the step, with one (NeighbourGrid's) for the steps the grid is reused.
//
// On a GPU slot-major: particle i's k-th neighbour is index[k * n + i], so that the threads of
// neighbouring particles read adjacent words. On a CPU particle-major, index[i * capacity + k],
// so that each thread writes and reads its particles' neighbours in sequence. A particle with
// more neighbours than the capacity keeps its count (above the capacity) and the passes scan
// the grid for it. So does a particle the recording pass did not record (a count of 0: each
// recorded particle counts itself): the fluids record their fluid particles, and with a skin
// a solid particle that detaches later in the list's life is fluid from then on.
#include <cstdint>
#include <type_traits>

#include "solvo/buffer.hpp"
#include "solvo/neighbour_grid.hpp"

namespace solvo {

struct NeighbourListView {
  /// Neighbours of each particle (itself included); above capacity: overflow; 0: not recorded
  Index* count;
  Index* index;  ///< capacity slots per particle: particle i's k-th is index[i ps + k ss]
  Index particle_stride, slot_stride;  ///< ps, ss: 1 and n (GPU) or capacity and 1 (CPU)
  int capacity;
};

/// How a pass meets particle i's neighbours, as a type, so that one pass compiles for each:
/// nb(x, i, xi, f) calls f(j, xi - x[j], |xi - x[j]|^2) as for_each_neighbour does.

/// T: the grids each is compiled for (Topology; any by default).

/// From the grid.
template <Topology T = Topology::any>
struct GridNeighbours {
  GridView grid;
  template <class F>
  SOLVO_HD void operator()(const Vec3* x, Index, Vec3 xi, F&& f) const {
    for_each_neighbour<T>(grid, x, xi, f);
  }
};

/// From the grid, recording them into the list as it goes: those within the list radius
/// (h + skin) recorded, those within h passed on. Skin false: a grid without a skin (the list
/// radius is h), scanned as it is.
template <Topology T = Topology::any, bool Skin = true>
struct RecordedNeighbours {
  GridView grid;
  NeighbourListView list;
  template <class F>
  SOLVO_HD void operator()(const Vec3* x, Index i, Vec3 xi, F&& f) const {
    Index count = 0;
    const Index cap = Index(list.capacity);
    Index* slot = list.index + i * list.particle_stride;
    const Real h2 = grid.radius2;
    GridView scanned = grid;  // to the list radius
    if (Skin && scanned.list_radius2 > scanned.radius2) scanned.radius2 = scanned.list_radius2;
    for_each_neighbour<T>(scanned, x, xi, [&](Index j, Vec3 r, Real r2) {
      if (count < cap) *slot = j, slot += list.slot_stride;
      ++count;
      if (!Skin || r2 < h2) f(j, r, r2);
    });
    list.count[i] = count;
  }
};

/// From the list recorded since the grid's last build, each pair tested against h, or from
/// the grid where the list overflowed. Skin false: a list recorded to h (a grid without a
/// skin, read in the step of its build), whose pairs need no test.
template <Topology T = Topology::any, bool Skin = true>
struct ListedNeighbours {
  GridView grid;
  NeighbourListView list;
  template <class F>
  SOLVO_HD void operator()(const Vec3* x, Index i, Vec3 xi, F&& f) const {
    const Index count = list.count[i];
    if (count > Index(list.capacity) || count == 0) {  // overflowed, or not recorded
      for_each_neighbour<T>(grid, x, xi, f);
      return;
    }
    const Index* slot = list.index + i * list.particle_stride;
    const Real h2 = grid.radius2;
    // Positions as the build wrapped them, moved less than skin / 2 since: only a particle
    // within h of a seam has neighbours across it, one period away (kSeamFastPaths: on the
    // GPU every particle of a periodic grid takes the nearest image).
    const bool images =
        T != Topology::closed && grid.periodic && (!kSeamFastPaths || grid.near_seam(xi));
    for (Index k = 0; k < count; ++k, slot += list.slot_stride) {
      const Index j = *slot;
      const Vec3 d = xi - x[j];
      const Vec3 r = images ? grid.nearest_of_wrapped(d) : d;
      const Real r2 = dot(r, r);
      if (!Skin || r2 < h2) f(j, r, r2);
    }
  }
};

/// run(nb) with nb where a pass meets its neighbours: the list where there is one (list.count
/// set; when MayRecord and `record`, Recorded, recording it), else the grid; compiled for the
/// grid's topology (with_topology) and for grids with and without a skin (without one a
/// listed pair needs no test against h: the test cost the sphere pour 2.5 % on an H100).
template <bool MayRecord, class Run>
void with_neighbours(const GridView& grid, const NeighbourListView& list, Run&& run,
                     bool record = MayRecord) {
  with_topology(grid, [&](auto topology) {
    constexpr Topology T = decltype(topology)::value;
    if (!list.count) {
      run(GridNeighbours<T>{grid});
      return;
    }
    const auto listed = [&](auto skin) {
      constexpr bool S = decltype(skin)::value;
      if constexpr (MayRecord) {
        if (record) {
          run(RecordedNeighbours<T, S>{grid, list});
          return;
        }
      }
      run(ListedNeighbours<T, S>{grid, list});
    };
    if (grid.list_radius2 > grid.radius2)
      listed(std::true_type{});
    else
      listed(std::false_type{});
  });
}

/// The storage behind a NeighbourListView.
class NeighbourList {
 public:
  /// This step's list, room for `capacity` neighbours of each of n particles, and whether the
  /// first pass must record it (record: the grid was built since it was last recorded, or
  /// n or the capacity changed; with a skin every count is then 0, not recorded, else the
  /// contents are undefined). A capacity of 0, or one
  /// whose n x capacity slots would not fit an Index: no list (an empty view, every pass
  /// scans the grid).
  NeighbourListView prepare(Backend& backend, const NeighbourGrid& grid, Index n, int capacity,
                            bool& record) {
    if (std::int64_t(n) * capacity > std::int64_t(max_slots)) capacity = 0;
    record = grid.generation() != generation_ || n != n_ || capacity != capacity_;
    if (capacity == 0) return NeighbourListView{};
    generation_ = grid.generation();
    n_ = n;
    capacity_ = capacity;
    count_.resize(backend, n);
    index_.resize(backend, n * Index(capacity));
    // The particles the recording pass skips read as not recorded (ListedNeighbours). Only
    // a list that outlives its step (a skin) can be read for them: phases change after the
    // force passes.
    if (record && grid.skin() > 0) backend.fill_zero(count_.data(), std::size_t(n) * sizeof(Index));
    const bool gpu = backend.kind() == BackendKind::cuda;
    return {count_.data(), index_.data(), gpu ? 1 : Index(capacity), gpu ? n : 1, capacity};
  }
  static constexpr Index max_slots = 0x7fffffff;

 private:
  Buffer<Index> count_, index_;
  std::uint64_t generation_ = ~std::uint64_t(0);
  Index n_ = -1;
  int capacity_ = -1;
};

}  // namespace solvo
