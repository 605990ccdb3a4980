#include "solvo/neighbour_grid.hpp"

#include "solvo/state.hpp"

#include <cmath>
#include <sstream>

#include "neighbour_grid_kernels.hpp"
#include "solvo/columns.hpp"

namespace solvo {

NeighbourGrid::NeighbourGrid(Backend& backend, Vec3 domain_min, Vec3 domain_max,
                             Real support_radius, int cells_per_radius,
                             std::array<bool, 3> periodic, Real skin)
    : backend_(&backend),
      lo_(domain_min),
      hi_(domain_max),
      radius_(support_radius),
      reach_(cells_per_radius),
      periodic_(periodic),
      skin_(skin) {
  if (cells_per_radius != 1 && cells_per_radius != 2)
    throw Error("neighbour grid: cells per support radius must be 1 or 2, got " +
                std::to_string(cells_per_radius));
  if (!(support_radius > 0) || !std::isfinite(support_radius)) {
    std::ostringstream s;
    s << "neighbour grid: support radius must be positive and finite, got " << support_radius;
    throw Error(s.str());
  }
  if (!(skin >= 0) || !std::isfinite(skin)) {
    std::ostringstream s;
    s << "neighbour grid: the skin must be at least 0 and finite, got " << skin;
    throw Error(s.str());
  }
  // Cells reach h + skin: the search radius stays h.
  const double reach_radius = double(support_radius) + double(skin);
  if (!isfinite(domain_min) || !isfinite(domain_max))
    throw Error("neighbour grid: domain bounds must be finite, got " + to_string(domain_min) +
                " to " + to_string(domain_max));
  std::int64_t cells = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = double(at(domain_max, axis)) - double(at(domain_min, axis));
    if (!(extent >= 0))
      throw Error("neighbour grid: domain minimum " + to_string(domain_min) +
                  " exceeds its maximum " + to_string(domain_max));
    if (periodic_[axis] && !(extent >= 2 * reach_radius)) {
      std::ostringstream s;
      s << "neighbour grid: the periodic axis "
        << "xyz"[axis] << " is " << extent
        << " m long, shorter than two support radii (2 (h + skin) = " << 2 * reach_radius << " m)";
      throw Error(s.str());
    }
    // Closed axes: cells of (h + skin) / reach, the last one reaching past the domain.
    // Periodic axes: as many whole cells of at least that as the period holds, so that they
    // tile it.
    const double n = periodic_[axis]
                         ? std::max(1.0, std::floor(extent * reach_ / reach_radius * (1 + 1e-12)))
                         : std::max(1.0, std::ceil(extent * reach_ / reach_radius));
    if (n > double(max_cells) || double(cells) * n > double(max_cells)) {
      std::ostringstream s;
      s << "neighbour grid: domain " << to_string(domain_min) << " to " << to_string(domain_max)
        << " with support radius " << support_radius << " needs more than " << max_cells
        << " cells; enlarge the radius or shrink the domain";
      throw Error(s.str());
    }
    dims_[axis] = int(n);
    cells *= std::int64_t(n);
  }
  // cells + 1 bin starts plus the end: the last bin holds non-finite positions.
  cell_start_.resize(backend, Index(cells + 2));
  backend.fill_zero(cell_start_.data(), std::size_t(cells + 2) * sizeof(Index));
}

GridView NeighbourGrid::view() const {
  const Real inv = Real(reach_) / (radius_ + skin_);
  GridView g{lo_,      {inv, inv, inv}, radius_ * radius_, dims_[0], dims_[1],
             dims_[2], reach_,          cell_start_.data()};
  g.list_radius2 = (radius_ + skin_) * (radius_ + skin_);
  for (int a = 0; a < 3; ++a) {
    if (!periodic_[a]) continue;
    const double length = double(at(hi_, a)) - double(at(lo_, a));
    g.periodic |= 1 << a;
    at(g.period, a) = Real(length);
    at(g.inv_period, a) = Real(1 / length);
    at(g.inv_cell, a) = Real(dims_[a] / length);
  }
  return g;
}

void NeighbourGrid::build(ParticleSet& particles, bool check_now) {
  if (&particles.backend() != backend_)
    throw Error("neighbour grid: the particle set lives on another backend");
  check(particles);  // the last build's, if deferred
  const Index n = particles.size();
  cells_.resize(*backend_, n);
  order_.resize(*backend_, n);
  const View<Vec3> x = particles.field(columns::position);
  const auto cells = std::uint32_t(cell_count());
  // Non-finite positions get the extra bin `cells` and sort to the end: one bin count
  // read back after the whole build is queued tells whether there are any.
  SOLVO_RUN_KERNEL(*backend_, compute_cells, view(), x, cells, cells_.data());
  SOLVO_RUN_KERNEL(*backend_, sort_by_cell, View<const std::uint32_t>{cells_.data(), n}, cells + 1,
                   cell_start_.data(), order_.data());
  particles.reorder(order_.view());
  if (!finite_count_) finite_count_ = backend_->read_back(sizeof(Index));
  finite_count_->start(cell_start_.data() + cells);
  unchecked_ = true;
  built_size_ = n;
  built_layout_ = particles.layout();
  ++generation_;
  displacement_queued_ = false;
  if (skin_ > 0) {
    built_x_.resize(*backend_, n);
    backend_->copy(built_x_.data(), particles.field(columns::position).data,
                   std::size_t(n) * sizeof(Vec3));
  }
  if (check_now) check(particles);
}

bool NeighbourGrid::kept_layout(const ParticleSet& particles) const {
  return skin_ > 0 && built_size_ > 0 && particles.size() == built_size_ &&
         particles.layout() == built_layout_;
}

void NeighbourGrid::queue_displacement_check(const ParticleSet& particles) {
  if (!kept_layout(particles)) return;
  if (!displacement_read_) {
    displacement_.resize(*backend_, 1);
    displacement_read_ = backend_->read_back(sizeof(Real));
  }
  SOLVO_RUN_KERNEL(*backend_, largest_displacement_to,
                   View<const Vec3>(particles.field(columns::position)),
                   View<const Vec3>{built_x_.data(), built_size_}, displacement_.data());
  displacement_read_->start(displacement_.data());
  displacement_queued_ = true;
}

bool NeighbourGrid::update(ParticleSet& particles) {
  if (kept_layout(particles)) {
    if (!displacement_queued_) queue_displacement_check(particles);
    const Real moved2 = *static_cast<const Real*>(displacement_read_->wait());
    displacement_queued_ = false;
    // Half the skin each: two particles that approach each other close it together. A
    // non-finite position reads as infinitely far (build() then names it).
    if (moved2 <= Real(0.25) * skin_ * skin_) return false;
  }
  build(particles, false);
  return true;
}

void NeighbourGrid::save_state(State& state, const ParticleSet& particles) const {
  state.put("built_size", std::int64_t(built_size_));
  if (built_size_ == 0) return;
  state.put("cell_start", cell_start_.to_host());
  const auto cells = cells_.to_host();  // below 2^30 + 1: int32 holds them
  state.put("cells", std::vector<std::int32_t>(cells.begin(), cells.end()));
  // With a skin, the build holds on while the particles keep its layout.
  if (kept_layout(particles)) state.put("built_position", built_x_.to_host());
}

void NeighbourGrid::restore_state(const State& state, const ParticleSet& particles) {
  built_size_ = Index(state.get_one<std::int64_t>("built_size"));
  unchecked_ = false;
  // Without the build's positions (no skin, or the layout changed since the build) the next
  // update() builds again.
  built_layout_ = ~std::uint64_t(0);
  displacement_queued_ = false;
  if (built_size_ == 0) return;
  const auto start = state.get<Index>("cell_start");
  const auto stored = state.get<std::int32_t>("cells");
  const std::vector<std::uint32_t> cells(stored.begin(), stored.end());
  if (start.size() != std::size_t(cell_count()) + 2 || cells.size() != std::size_t(built_size_))
    throw Error("checkpoint: the neighbour grid does not match this scene's domain and radius");
  cell_start_.upload(*backend_, start);
  cells_.upload(*backend_, cells);
  order_.resize(*backend_, built_size_);
  if (skin_ > 0 && state.has("built_position")) {
    const auto x = state.get_vec3("built_position");
    if (x.size() != std::size_t(built_size_) || particles.size() != built_size_)
      throw Error("checkpoint: the neighbour grid's build positions do not match its particles");
    built_x_.upload(*backend_, x);
    built_layout_ = particles.layout();
  }
}

void NeighbourGrid::check(const ParticleSet& particles) {
  if (!unchecked_) return;
  unchecked_ = false;
  const Index n = built_size_;
  const Index finite = *static_cast<const Index*>(finite_count_->wait());
  if (finite < n) {
    const Vec3 p = particles.download(columns::position)[finite];
    const std::int32_t id = particles.download(columns::id)[finite];
    throw Error("neighbour grid: particle " + std::to_string(order_.at(finite)) + " (id " +
                std::to_string(id) + ") has a non-finite position " + to_string(p));
  }
}

}  // namespace solvo
