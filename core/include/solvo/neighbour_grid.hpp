#pragma once
// Uniform-grid neighbour search (Hoetzlein 2014, "Fast fixed-radius nearest neighbors").
//
// Cells of the support radius h (or h / 2). build() computes every particle's cell,
// counting-sorts the particles by linear cell index (x fastest) and reorders every column
// of the particle set to that order, so that neighbours lie close in memory and the
// cells of a row along x form one contiguous index range. Kernels iterate the cells
// around a particle with for_each_neighbour(); there is no neighbour cap. With a skin
// (Verlet's list radius, as molecular dynamics codes reuse their lists) the cells are
// h + skin wide and the grid is rebuilt only when some particle has moved skin / 2.
//
// Domain policy: the grid covers [domain_min, domain_max]; along periodic axes (a channel
// that repeats) it wraps instead. Along a closed axis a particle outside it is
// clamped into the nearest border cell. Clamping is monotone and 1-Lipschitz in the cell
// index, so two particles closer than h still land in adjacent cells and the search stays
// exact; only its speed suffers if many particles leave. Non-finite positions are an
// error naming the particle.
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <type_traits>

#include "solvo/buffer.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/vec3.hpp"
#include "solvo/view.hpp"

namespace solvo {

/// Whether periodic searches take the closed box's path for particles away from the seams
/// (the stencil's plain scan, the list read without the nearest image). On the CPU that
/// saves the wrapping's work; on the GPU the branch splits warps and doubles the inlined
/// pair code, which costs more than it saves (bench/periodic.sh on an H100, 2026-12-24:
/// the channel +34 % over the closed box with it, +2.6 % without), so there every particle
/// takes the periodic path.
#if defined(__CUDA_ARCH__)
inline constexpr bool kSeamFastPaths = false;
#else
inline constexpr bool kSeamFastPaths = true;
#endif

/// What kernels need to iterate neighbours: passed to them by value.
struct GridView {
  Vec3 origin;
  Vec3 inv_cell;  ///< 1 / cell size, per axis (cells tile a periodic axis exactly)
  Real radius2;   ///< squared support radius
  int nx, ny, nz;
  int reach;                ///< cells per support radius: neighbours lie within `reach` cells
  const Index* cell_start;  ///< offsets into the sorted particles; cell c is [start[c], start[c+1])
  /// Periodic axes, bit a for axis a (0: a closed box, the common case); on them a particle
  /// meets the nearest image of each neighbour, the domain's length `period` away.
  int periodic = 0;
  Vec3 period{0, 0, 0};      ///< the domain's length along periodic axes, 0 along the others
  Vec3 inv_period{0, 0, 0};  ///< 1 / period, 0 along closed axes
  /// Squared radius a neighbour list records to: (h + skin)^2 (NeighbourGrid's skin), so that
  /// the list holds every pair within h until some particle has moved skin / 2 since the
  /// build; radius2 where it is not set.
  Real list_radius2 = 0;

  SOLVO_HD static int axis_cell(Real coord, Real origin_axis, Real inv, int n) {
    // Clamping before the cast keeps huge values from overflowing it; a NaN fails the
    // first comparison and lands in cell 0 (build() reports it as an error anyway).
    Real f = (coord - origin_axis) * inv;
    f = f > Real(0) ? f : Real(0);
    f = f < Real(n - 1) ? f : Real(n - 1);
    return int(f);
  }
  /// The cell along a periodic axis: the coordinate wrapped into the period first, so that
  /// a particle that left the domain since the last build finds its neighbours across it.
  SOLVO_HD static int periodic_cell(Real coord, Real origin_axis, Real inv, int n) {
    Real f = (coord - origin_axis) * inv;
    f -= Real(n) * std::floor(f / Real(n));
    return axis_cell(f, Real(0), Real(1), n);
  }
  SOLVO_HD int cell(Real coord, int axis) const {
    const Real o = axis == 0 ? origin.x : axis == 1 ? origin.y : origin.z;
    const Real inv = axis == 0 ? inv_cell.x : axis == 1 ? inv_cell.y : inv_cell.z;
    const int n = axis == 0 ? nx : axis == 1 ? ny : nz;
    return periodic & (1 << axis) ? periodic_cell(coord, o, inv, n) : axis_cell(coord, o, inv, n);
  }
  SOLVO_HD std::uint32_t cell_of(Vec3 p) const {
    const int cx = cell(p.x, 0), cy = cell(p.y, 1), cz = cell(p.z, 2);
    return (std::uint32_t(cz) * std::uint32_t(ny) + std::uint32_t(cy)) * std::uint32_t(nx) +
           std::uint32_t(cx);
  }
  /// The nearest image of a separation r = x_i - x_j (r itself along closed axes).
  SOLVO_HD Vec3 minimum_image(Vec3 r) const {
    r.x -= period.x * std::floor(r.x * inv_period.x + Real(0.5));
    r.y -= period.y * std::floor(r.y * inv_period.y + Real(0.5));
    r.z -= period.z * std::floor(r.z * inv_period.z + Real(0.5));
    return r;
  }
  /// minimum_image for a separation of particles whose positions lie in the domain, wrapped by
  /// the last build and moved less than half a period since: at most one period off, so a
  /// compare per axis instead of a rounding.
  SOLVO_HD Vec3 nearest_of_wrapped(Vec3 r) const {
    const Real hx = Real(0.5) * period.x, hy = Real(0.5) * period.y, hz = Real(0.5) * period.z;
    if (r.x > hx && hx > 0) r.x -= period.x;
    if (r.x < -hx) r.x += period.x;
    if (r.y > hy && hy > 0) r.y -= period.y;
    if (r.y < -hy) r.y += period.y;
    if (r.z > hz && hz > 0) r.z -= period.z;
    if (r.z < -hz) r.z += period.z;
    return r;
  }
  /// Whether some periodic axis holds no more than the stencil's 2 reach + 1 cells: the
  /// neighbour loops scan such an axis whole, with nearest images.
  SOLVO_HD bool narrow_period() const {
    const int n[3] = {nx, ny, nz};
    for (int a = 0; a < 3; ++a)
      if ((periodic & (1 << a)) && 2 * reach + 1 >= n[a]) return true;
    return false;
  }
  /// Whether p lies within h of a seam along some periodic axis (or outside the domain
  /// along one): a particle that does not meets every neighbour within h without an image.
  SOLVO_HD bool near_seam(Vec3 p) const {
    return seam_axis(p.x, origin.x, period.x, radius2) ||
           seam_axis(p.y, origin.y, period.y, radius2) ||
           seam_axis(p.z, origin.z, period.z, radius2);
  }
  SOLVO_HD static bool seam_axis(Real c, Real o, Real period, Real r2) {
    if (!(period > Real(0))) return false;
    const Real a = c - o, b = o + period - c;
    return !(a >= Real(0) && b >= Real(0) && a * a >= r2 && b * b >= r2);
  }
  /// wrap() for a point that lies within one period of the domain along each periodic axis
  /// (a particle wrapped by the last build and moved since): a compare or two per axis
  /// instead of a rounding; a point farther out takes wrap()'s rounding.
  SOLVO_HD Vec3 wrap_near(Vec3 p) const {
    const Vec3 q{near_axis(p.x, origin.x, period.x), near_axis(p.y, origin.y, period.y),
                 near_axis(p.z, origin.z, period.z)};
    const bool inside = in_period(q.x, origin.x, period.x) && in_period(q.y, origin.y, period.y) &&
                        in_period(q.z, origin.z, period.z);
    return inside ? q : wrap(p);
  }
  SOLVO_HD static Real near_axis(Real c, Real o, Real period) {
    if (period > Real(0)) {
      if (c < o)
        c += period;
      else if (c >= o + period)
        c -= period;
    }
    return c;
  }
  SOLVO_HD static bool in_period(Real c, Real o, Real period) {
    return !(period > Real(0)) || (c >= o && c < o + period);
  }
  /// p moved into the domain along periodic axes (unchanged along closed ones).
  SOLVO_HD Vec3 wrap(Vec3 p) const {
    p.x -= period.x * std::floor((p.x - origin.x) * inv_period.x);
    p.y -= period.y * std::floor((p.y - origin.y) * inv_period.y);
    p.z -= period.z * std::floor((p.z - origin.z) * inv_period.z);
    return p;
  }
};

/// The grids a neighbour loop is compiled for: any (closed or periodic, decided per
/// particle), closed, periodic (every periodic axis longer than the stencil) or
/// narrow_period (some periodic axis scanned whole: GridView::narrow_period). A kernel
/// compiled for one and launched by the grid's (with_topology) carries only that loop.
/// Inlined with the closed and the periodic scans together, wcsph's force pass took 90
/// registers a thread on CUDA instead of 72, and the sphere pour ran 11 % slower on an H100.
enum class Topology { any, closed, periodic, narrow_period };

/// run(std::integral_constant<Topology, T>{}) with T the grid's.
template <class Run>
void with_topology(const GridView& g, Run&& run) {
  if (!g.periodic)
    run(std::integral_constant<Topology, Topology::closed>{});
  else if (g.narrow_period())
    run(std::integral_constant<Topology, Topology::narrow_period>{});
  else
    run(std::integral_constant<Topology, Topology::periodic>{});
}

namespace detail {
/// The rows of cells [x0, x1] x [y0, y1] x [z0, z1] (indices within the grid) around xi, as
/// in a closed box: cut(row, a, b) may narrow a row's cells [a, b] (and returns false to skip
/// it), then f(j, xi - x[j], |xi - x[j]|^2) runs for the particles j of what is left within h.
template <class Cut, class F>
SOLVO_HD SOLVO_INLINE void scan_rows(const GridView& g, const Vec3* x, Vec3 xi, int x0, int x1,
                                     int y0, int y1, int z0, int z1, Cut&& cut, F&& f) {
  // The grid's fields in locals, as in scan_periodic_rows.
  const std::uint32_t nx = std::uint32_t(g.nx), ny = std::uint32_t(g.ny);
  const Index* start = g.cell_start;
  const Real radius2 = g.radius2;
  for (int z = z0; z <= z1; ++z) {
    for (int y = y0; y <= y1; ++y) {
      const std::uint32_t row = (std::uint32_t(z) * ny + std::uint32_t(y)) * nx;
      int a = x0, b = x1;
      if (!cut(row, a, b)) continue;
      const Index end = start[row + std::uint32_t(b) + 1];
      for (Index j = start[row + std::uint32_t(a)]; j < end; ++j) {
        const Vec3 r = xi - x[j];
        const Real r2 = dot(r, r);
        if (r2 < radius2) f(j, r, r2);
      }
    }
  }
}

/// The stencil's rows of cells around xi in a grid with periodic axes: along each axis the
/// 2 reach + 1 cells around xi's, wrapped around periodic axes, and a row along a periodic x
/// split where it wraps. Cells met across the period hold their particles' images one
/// period away: each span of cells carries that shift, so a candidate costs what it costs in
/// a closed box. An axis with no more than 2 reach + 1 cells is scanned whole, once, and takes
/// the nearest image per candidate instead. As scan_stencil below.
/// The rows of scan_periodic_stencil: cells [lo, hi] per axis, unwrapped (a cell index
/// below 0 or past the last is the cell a period away, its particles shifted by the period).
/// Whole: some axis is scanned whole, and the nearest image is taken per candidate along it.
template <bool Whole, class Cut, class F>
SOLVO_HD SOLVO_INLINE void scan_periodic_rows(const GridView& g, const Vec3* x, Vec3 xw,
                                              const int* lo, const int* hi, Vec3 period,
                                              Vec3 inv_period, Cut&& cut, F&& f) {
  // Everything the loops read in locals: f may store through pointers (a neighbour list),
  // after which the compiler would read the grid's fields again.
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const Index* start = g.cell_start;
  const Real radius2 = g.radius2, px = g.period.x, py = g.period.y, pz = g.period.z;
  const int z0 = lo[2], z1 = hi[2], y0 = lo[1], y1 = hi[1];
  // Rows along x: one span, or two where the stencil wraps around a periodic x.
  int a0 = lo[0], b0 = hi[0], a1 = 0, b1 = -1;
  Real shift1 = 0;  // added to x_j.x in the second span
  if (lo[0] < 0) {
    a0 = 0, a1 = lo[0] + nx, b1 = nx - 1, shift1 = -px;
  } else if (hi[0] >= nx) {
    b0 = nx - 1, a1 = 0, b1 = hi[0] - nx, shift1 = px;
  }
  for (int uz = z0; uz <= z1; ++uz) {
    const int z = uz < 0 ? uz + nz : uz >= nz ? uz - nz : uz;
    const Real sz = uz < 0 ? -pz : uz >= nz ? pz : Real(0);
    for (int uy = y0; uy <= y1; ++uy) {
      const int y = uy < 0 ? uy + ny : uy >= ny ? uy - ny : uy;
      const Real sy = uy < 0 ? -py : uy >= ny ? py : Real(0);
      const std::uint32_t row =
          (std::uint32_t(z) * std::uint32_t(ny) + std::uint32_t(y)) * std::uint32_t(nx);
      for (int s = 0; s < 2; ++s) {
        int a = s == 0 ? a0 : a1, b = s == 0 ? b0 : b1;
        if (a > b || !cut(row, a, b)) continue;
        // xi - (x_j + shift) = image - x_j
        const Vec3 image = xw - Vec3{s == 0 ? Real(0) : shift1, sy, sz};
        const Index end = start[row + std::uint32_t(b) + 1];
        for (Index j = start[row + std::uint32_t(a)]; j < end; ++j) {
          Vec3 r = image - x[j];
          if constexpr (Whole) {
            r.x -= period.x * std::floor(r.x * inv_period.x + Real(0.5));
            r.y -= period.y * std::floor(r.y * inv_period.y + Real(0.5));
            r.z -= period.z * std::floor(r.z * inv_period.z + Real(0.5));
          }
          const Real r2 = dot(r, r);
          if (r2 < radius2) f(j, r, r2);
        }
      }
    }
  }
}

/// The stencil's rows of cells around xi in a grid with periodic axes: along each axis the
/// 2 reach + 1 cells around xi's, wrapped around periodic axes, and a row along a periodic x
/// split where it wraps. Cells met across the period hold their particles' images one
/// period away: each span of cells carries that shift, so a candidate costs what it costs in
/// a closed box. An axis with no more than 2 reach + 1 cells is scanned whole, once, and takes
/// the nearest image per candidate instead. As scan_stencil below.
/// T: periodic (no axis scanned whole), narrow_period (some) or any (either, as the grid is).
template <Topology T, class Cut, class F>
SOLVO_HD SOLVO_INLINE void scan_periodic_stencil(const GridView& g, const Vec3* x, Vec3 xi,
                                                 Cut&& cut, F&& f) {
  const int R = g.reach;
  const int n[3] = {g.nx, g.ny, g.nz};
  const Vec3 xw = g.wrap_near(xi);  // the frame of the cells' particles, as they were built
  const Real w[3] = {xw.x, xw.y, xw.z}, o[3] = {g.origin.x, g.origin.y, g.origin.z};
  const Real inv[3] = {g.inv_cell.x, g.inv_cell.y, g.inv_cell.z};
  int lo[3], hi[3], whole = 0;
  for (int a = 0; a < 3; ++a) {
    // xw lies in the domain along periodic axes: its cell needs no wrapping either.
    const int c = GridView::axis_cell(w[a], o[a], inv[a], n[a]);
    if (!(g.periodic & (1 << a))) {
      lo[a] = c > R ? c - R : 0;
      hi[a] = c + R < n[a] ? c + R : n[a] - 1;
    } else if (2 * R + 1 >= n[a]) {
      lo[a] = 0, hi[a] = n[a] - 1, whole |= 1 << a;
    } else {
      lo[a] = c - R, hi[a] = c + R;
    }
  }
  if constexpr (T != Topology::narrow_period) {
    if (T == Topology::periodic || !whole) {
      // A stencil that stays inside the grid (xi at least reach cells from the seams, most
      // particles) meets no image: the closed box's scan, without the wrapping's work per row.
      if (kSeamFastPaths && lo[0] >= 0 && lo[1] >= 0 && lo[2] >= 0 && hi[0] < n[0] &&
          hi[1] < n[1] && hi[2] < n[2])
        scan_rows(g, x, xw, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], cut, f);
      else
        scan_periodic_rows<false>(g, x, xw, lo, hi, Vec3{0, 0, 0}, Vec3{0, 0, 0}, cut, f);
      return;
    }
  }
  // Axes scanned whole: the nearest image per candidate, along them only.
  const Vec3 period{whole & 1 ? g.period.x : Real(0), whole & 2 ? g.period.y : Real(0),
                    whole & 4 ? g.period.z : Real(0)};
  const Vec3 inv_period{whole & 1 ? g.inv_period.x : Real(0), whole & 2 ? g.inv_period.y : Real(0),
                        whole & 4 ? g.inv_period.z : Real(0)};
  scan_periodic_rows<true>(g, x, xw, lo, hi, period, inv_period, cut, f);
}

/// The stencil's rows of cells around xi, (2 reach + 1)^2 of them, each 2 reach + 1 cells
/// along x: cut(row, a, b) may narrow a row's cells [a, b] (and returns false to skip it),
/// then f(j, xi - x[j], |xi - x[j]|^2) runs for the particles j of what is left within h.
template <Topology T, class Cut, class F>
SOLVO_HD SOLVO_INLINE void scan_stencil(const GridView& g, const Vec3* x, Vec3 xi, Cut&& cut,
                                        F&& f) {
  if constexpr (T == Topology::periodic || T == Topology::narrow_period) {
    scan_periodic_stencil<T>(g, x, xi, cut, f);
    return;
  } else if constexpr (T == Topology::any) {
    if (g.periodic) {
      scan_periodic_stencil<T>(g, x, xi, cut, f);
      return;
    }
  }
  const int cx = GridView::axis_cell(xi.x, g.origin.x, g.inv_cell.x, g.nx);
  const int cy = GridView::axis_cell(xi.y, g.origin.y, g.inv_cell.y, g.ny);
  const int cz = GridView::axis_cell(xi.z, g.origin.z, g.inv_cell.z, g.nz);
  const int R = g.reach;
  const int x0 = cx > R ? cx - R : 0;
  const int x1 = cx + R < g.nx ? cx + R : g.nx - 1;
  const int z0 = cz > R ? cz - R : 0;
  const int z1 = cz + R < g.nz ? cz + R : g.nz - 1;
  const int y0 = cy > R ? cy - R : 0;
  const int y1 = cy + R < g.ny ? cy + R : g.ny - 1;
  scan_rows(g, x, xi, x0, x1, y0, y1, z0, z1, cut, f);
}
}  // namespace detail

/// Calls f(j, xi - x[j], |xi - x[j]|^2) for every particle j with |xi - x[j]| < h,
/// including the particle at xi itself (xi - x[j]: the nearest image along periodic axes). `x`
/// holds the positions in grid order. With cells of size h it scans the 27 cells around xi; with
/// cells of h / 2 (reach 2) the 125 cells of a (2.5 h)^3 block, 42 % less volume for more, shorter
/// ranges. (Cutting each row to the sphere of radius h, a third fewer candidates for a square root
/// per row, was measured slower: 5 % on an H100, 50 % on a 2-core CPU; docs/validation.md.)
/// T: the grids it is compiled for (Topology; any by default).
template <Topology T = Topology::any, class F>
SOLVO_HD SOLVO_INLINE void for_each_neighbour(const GridView& g, const Vec3* x, Vec3 xi, F&& f) {
  detail::scan_stencil<T>(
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
  detail::scan_stencil<Topology::any>(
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

  /// Cells of size (h + skin) / cells_per_radius (1 or 2). Throws when the radius is not
  /// positive and finite, the skin negative, the domain is empty or inverted, or the domain
  /// would need more than max_cells cells.
  /// Along the axes with `periodic` set the domain repeats: the cells tile it exactly (at
  /// least (h + skin) / cells_per_radius wide), build() wraps positions into it, and neighbours
  /// meet across it; such an axis must be at least 2 (h + skin) long (one image of each).
  /// With a skin the grid stays valid after a build until some particle has moved skin / 2
  /// (update()): a particle j within h of x_i then lies in a cell of x_i's stencil, which
  /// reaches h + skin, and a neighbour list recorded to h + skin (GridView::list_radius2)
  /// still holds every pair within h.
  NeighbourGrid(Backend& backend, Vec3 domain_min, Vec3 domain_max, Real support_radius,
                int cells_per_radius = 1, std::array<bool, 3> periodic = {false, false, false},
                Real skin = 0);

  /// Wraps positions into the domain along periodic axes, sorts the particle set by cell
  /// (reordering every column) and builds the cell table.
  /// Throws when a position is not finite (such particles sort past every cell, so that
  /// neighbour loops never meet them). That check reads a count back from the device
  /// (a ReadBack queued behind the build): with `check_now` false it is read at the next
  /// build() or check(), waiting for this build alone, not for the work queued after it
  /// (the simulation loop defers it so: the GPU's queue never drains for it).
  void build(ParticleSet& particles, bool check_now = true);
  /// What the simulation runs each step: build() without a skin; with one, build() only when
  /// the particles were appended, removed or reordered since the last build, or some particle
  /// has moved more than skin / 2 since (the displacement check queued last, or one queued and
  /// waited for now). Returns whether it built.
  bool update(ParticleSet& particles);
  /// Queues the largest displacement since the last build (a reduction and its copy to the
  /// host), for the next update() to read: queued at the end of a step, it is done before the
  /// next step's work is, and update() waits for it alone. Nothing without a skin.
  void queue_displacement_check(const ParticleSet& particles);
  /// Counts builds: a neighbour list recorded at one generation holds until the next.
  std::uint64_t generation() const { return generation_; }
  Real skin() const { return skin_; }
  /// Throws for a non-finite position the last build found, if not checked yet.
  void check(const ParticleSet& particles);
  /// For checkpoints: the cell table of the last build (work that runs before this step's
  /// build, such as adding particles, still reads it), and its restoration on a restart of
  /// `particles` (restored first). With a skin also the build's positions, while the build
  /// holds for the particle set: the resumed run reuses the grid for as long as the
  /// uninterrupted one would have, bit for bit.
  void save_state(State& state, const ParticleSet& particles) const;
  void restore_state(const State& state, const ParticleSet& particles);

  /// Valid after build() until the particle set changes.
  GridView view() const;

  Real support_radius() const { return radius_; }
  int cells_per_radius() const { return reach_; }
  Vec3 domain_min() const { return lo_; }
  Vec3 domain_max() const { return hi_; }
  int cells(int axis) const { return dims_[axis]; }
  bool periodic(int axis) const { return periodic_[axis]; }
  std::int64_t cell_count() const { return std::int64_t(dims_[0]) * dims_[1] * dims_[2]; }

 private:
  /// With a skin: the particles keep the layout of the last build (no append, removal,
  /// reorder or restore since), so only their displacement can call for a build.
  bool kept_layout(const ParticleSet& particles) const;

  Backend* backend_;
  Vec3 lo_, hi_;
  Real radius_;
  int reach_;
  int dims_[3];
  std::array<bool, 3> periodic_;
  Buffer<Index> cell_start_;
  Buffer<std::uint32_t> cells_;
  Buffer<Index> order_;
  bool unchecked_ = false;  ///< the last build's finiteness not read back yet
  Index built_size_ = 0;
  Real skin_ = 0;
  std::uint64_t generation_ = 0;
  std::uint64_t built_layout_ = 0;  ///< the particle set's layout() after the last build
  Buffer<Vec3> built_x_;            ///< with a skin: the positions of the last build
  Buffer<Real> displacement_;       ///< the queued check's largest squared displacement
  std::unique_ptr<ReadBack> displacement_read_;
  bool displacement_queued_ = false;
  /// The last build's count of finite positions, read back without waiting for later work.
  std::unique_ptr<ReadBack> finite_count_;
};

}  // namespace solvo
