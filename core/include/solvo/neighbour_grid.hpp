#pragma once
// Uniform-grid neighbour search (Hoetzlein 2014, "Fast fixed-radius nearest neighbors").
//
// The cell size equals the support radius h. build() computes every particle's cell,
// counting-sorts the particles by linear cell index (x fastest) and reorders every column
// of the particle set to that order, so that neighbours lie close in memory and the
// three cells of a row along x form one contiguous index range. Kernels iterate the 27
// cells around a particle with for_each_neighbour(); there is no neighbour cap.
//
// Domain policy: the grid covers [domain_min, domain_max]. A particle outside it is
// clamped into the nearest border cell. Clamping is monotone and 1-Lipschitz in the cell
// index, so two particles closer than h still land in adjacent cells and the search stays
// exact; only its speed suffers if many particles leave. Non-finite positions are an
// error naming the particle.
#include <cstdint>
#include <memory>

#include "solvo/buffer.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/vec3.hpp"
#include "solvo/view.hpp"

namespace solvo {

/// What kernels need to iterate neighbours: passed to them by value.
struct GridView {
  Vec3 origin;
  Real inv_cell;  ///< 1 / cell size
  Real radius2;   ///< squared support radius
  int nx, ny, nz;
  int reach;                ///< cells per support radius: neighbours lie within `reach` cells
  const Index* cell_start;  ///< offsets into the sorted particles; cell c is [start[c], start[c+1])

  SOLVO_HD static int axis_cell(Real coord, Real origin_axis, Real inv, int n) {
    // Clamping before the cast keeps huge values from overflowing it; a NaN fails the
    // first comparison and lands in cell 0 (build() reports it as an error anyway).
    Real f = (coord - origin_axis) * inv;
    f = f > Real(0) ? f : Real(0);
    f = f < Real(n - 1) ? f : Real(n - 1);
    return int(f);
  }
  SOLVO_HD std::uint32_t cell_of(Vec3 p) const {
    const int cx = axis_cell(p.x, origin.x, inv_cell, nx);
    const int cy = axis_cell(p.y, origin.y, inv_cell, ny);
    const int cz = axis_cell(p.z, origin.z, inv_cell, nz);
    return (std::uint32_t(cz) * std::uint32_t(ny) + std::uint32_t(cy)) * std::uint32_t(nx) +
           std::uint32_t(cx);
  }
};

namespace detail {
/// The stencil's rows of cells around xi, (2 reach + 1)^2 of them, each 2 reach + 1 cells
/// along x: cut(row, a, b) may narrow a row's cells [a, b] (and returns false to skip it),
/// then f(j, xi - x[j], |xi - x[j]|^2) runs for the particles j of what is left within h.
template <class Cut, class F>
SOLVO_HD SOLVO_INLINE void scan_stencil(const GridView& g, const Vec3* x, Vec3 xi, Cut&& cut,
                                        F&& f) {
  const int cx = GridView::axis_cell(xi.x, g.origin.x, g.inv_cell, g.nx);
  const int cy = GridView::axis_cell(xi.y, g.origin.y, g.inv_cell, g.ny);
  const int cz = GridView::axis_cell(xi.z, g.origin.z, g.inv_cell, g.nz);
  const int R = g.reach;
  const int x0 = cx > R ? cx - R : 0;
  const int x1 = cx + R < g.nx ? cx + R : g.nx - 1;
  const int z0 = cz > R ? cz - R : 0;
  const int z1 = cz + R < g.nz ? cz + R : g.nz - 1;
  const int y0 = cy > R ? cy - R : 0;
  const int y1 = cy + R < g.ny ? cy + R : g.ny - 1;
  for (int z = z0; z <= z1; ++z) {
    for (int y = y0; y <= y1; ++y) {
      const std::uint32_t row =
          (std::uint32_t(z) * std::uint32_t(g.ny) + std::uint32_t(y)) * std::uint32_t(g.nx);
      int a = x0, b = x1;
      if (!cut(row, a, b)) continue;
      const Index end = g.cell_start[row + std::uint32_t(b) + 1];
      for (Index j = g.cell_start[row + std::uint32_t(a)]; j < end; ++j) {
        const Vec3 r = xi - x[j];
        const Real r2 = dot(r, r);
        if (r2 < g.radius2) f(j, r, r2);
      }
    }
  }
}
}  // namespace detail

/// Calls f(j, xi - x[j], |xi - x[j]|^2) for every particle j with |xi - x[j]| < h,
/// including the particle at xi itself. `x` holds the positions in grid order. With cells of
/// size h it scans the 27 cells around xi; with cells of h / 2 (reach 2) the 125 cells of a
/// (2.5 h)^3 block, 42 % less volume for more, shorter ranges. (Cutting each row to the
/// sphere of radius h, a third fewer candidates for a square root per row, was measured
/// slower: 5 % on an H100, 50 % on a 2-core CPU; docs/validation.md.)
template <class F>
SOLVO_HD SOLVO_INLINE void for_each_neighbour(const GridView& g, const Vec3* x, Vec3 xi, F&& f) {
  detail::scan_stencil(
      g, x, xi, [](std::uint32_t, int&, int&) { return true; }, f);
}

/// for_each_neighbour restricted to marked cells: each row of cells is cut to the span from
/// its first to its last cell with mask[cell] != 0, and rows with none are skipped. With a
/// mask of the cells that hold some particle of a kind, a pass that only wants neighbours of
/// that kind meets them all, in the same order as for_each_neighbour, and skips the rest of
/// the stencil (the excitation pass: buried solid particles scan no particles at all).
template <class F>
SOLVO_HD SOLVO_INLINE void for_each_neighbour_in(const GridView& g, const std::uint8_t* mask,
                                                 const Vec3* x, Vec3 xi, F&& f) {
  detail::scan_stencil(
      g, x, xi,
      [mask](std::uint32_t row, int& a, int& b) {
        while (a <= b && !mask[row + std::uint32_t(a)]) ++a;
        while (b > a && !mask[row + std::uint32_t(b)]) --b;
        return a <= b;
      },
      f);
}

class State;

class NeighbourGrid {
 public:
  /// Largest number of cells a grid may have.
  static constexpr std::int64_t max_cells = (std::int64_t(1) << 30) - 2;

  /// Cells of size h / cells_per_radius (1 or 2). Throws when the radius is not positive
  /// and finite, the domain is empty or inverted, or the domain would need more than
  /// max_cells cells.
  NeighbourGrid(Backend& backend, Vec3 domain_min, Vec3 domain_max, Real support_radius,
                int cells_per_radius = 1);

  /// Sorts the particle set by cell (reordering every column) and builds the cell table.
  /// Throws when a position is not finite (such particles sort past every cell, so that
  /// neighbour loops never meet them). That check reads a count back from the device
  /// (a ReadBack queued behind the build): with `check_now` false it is read at the next
  /// build() or check(), waiting for this build alone, not for the work queued after it
  /// (the simulation loop defers it so: the GPU's queue never drains for it).
  void build(ParticleSet& particles, bool check_now = true);
  /// Throws for a non-finite position the last build found, if not checked yet.
  void check(const ParticleSet& particles);
  /// For checkpoints: the cell table of the last build (work that runs before this step's
  /// build, such as adding particles, still reads it), and its restoration on a restart.
  void save_state(State& state) const;
  void restore_state(const State& state);

  /// Valid after build() until the particle set changes.
  GridView view() const;

  Real support_radius() const { return radius_; }
  int cells_per_radius() const { return reach_; }
  Vec3 domain_min() const { return lo_; }
  Vec3 domain_max() const { return hi_; }
  int cells(int axis) const { return dims_[axis]; }
  std::int64_t cell_count() const { return std::int64_t(dims_[0]) * dims_[1] * dims_[2]; }

 private:
  Backend* backend_;
  Vec3 lo_, hi_;
  Real radius_;
  int reach_;
  int dims_[3];
  Buffer<Index> cell_start_;
  Buffer<std::uint32_t> cells_;
  Buffer<Index> order_;
  bool unchecked_ = false;  ///< the last build's finiteness not read back yet
  Index built_size_ = 0;
  /// The last build's count of finite positions, read back without waiting for later work.
  std::unique_ptr<ReadBack> finite_count_;
};

}  // namespace solvo
