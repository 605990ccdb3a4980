#include "solvo/simulation.hpp"

#include "solvo_git_revision.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "solvo/columns.hpp"

namespace solvo {

const char* to_string(Stage stage) {
  switch (stage) {
    case Stage::neighbours:
      return "neighbours";
    case Stage::density:
      return "density";
    case Stage::forces:
      return "forces";
    case Stage::integrate:
      return "integrate";
    case Stage::phenomena:
      return "phenomena";
    case Stage::output:
      return "output";
  }
  return "?";
}

namespace {
void check_settings(const TimeSettings& s) {
  auto bad = [](const std::string& key, double v, const std::string& rule) {
    std::ostringstream m;
    m << "time settings: '" << key << "' = " << v << " " << rule;
    throw Error(m.str());
  };
  if (!(s.end_time >= 0) || !std::isfinite(s.end_time)) bad("end_time", s.end_time, "must be >= 0");
  if (!(s.dt_max > 0) || !std::isfinite(s.dt_max)) bad("dt_max", s.dt_max, "must be > 0");
  if (!(s.dt_min > 0) || !(s.dt_min <= s.dt_max))
    bad("dt_min", s.dt_min, "must lie in (0, dt_max]");
  if (!(s.output_interval >= 0) || !std::isfinite(s.output_interval))
    bad("output_interval", s.output_interval, "must be >= 0");
}
}  // namespace

Simulation::Simulation(Backend& backend, TimeSettings settings)
    : backend_(&backend), settings_(settings), particles_(backend) {
  check_settings(settings_);
}

Simulation::~Simulation() = default;

void Simulation::warn(const std::string& message) {
  warnings_.push_back(message);
  if (warning_sink_)
    warning_sink_(message);
  else
    std::cerr << "warning: " << message << '\n';
}

void Simulation::add_plugin(const std::string& name, std::unique_ptr<Plugin> plugin) {
  if (initialised_) throw Error("simulation: plugin '" + name + "' added after initialise()");
  plugins_.emplace_back(name, std::move(plugin));
}

void Simulation::schedule(Stage stage, const std::string& who, Work work, Access access) {
  stages_[int(stage)].push_back({who, std::move(work), std::move(access)});
}

void Simulation::schedule_resize(const std::string& who, Work work, Access access) {
  auto& works = stages_[int(Stage::neighbours)];
  // After the resize works already scheduled, before every other neighbours work.
  auto at = std::find_if(works.begin(), works.end(), [](const Scheduled& w) { return !w.resize; });
  works.insert(at, Scheduled{who, std::move(work), std::move(access), true});
}

void Simulation::limit_time_step(const std::string& who,
                                 std::function<double(const Simulation&)> limit) {
  limits_.push_back({who, std::move(limit)});
}

void Simulation::request_neighbours(Real support_radius, int cells_per_radius, Real skin) {
  if (!(support_radius > 0))
    throw Error("simulation: a neighbour search needs a positive support radius");
  if (!(skin >= 0)) throw Error("simulation: a neighbour search needs a skin of at least 0");
  requested_radius_ = std::max(requested_radius_, support_radius);
  requested_cells_per_radius_ = std::max(requested_cells_per_radius_, cells_per_radius);
  requested_skin_ = std::max(requested_skin_, skin);
}

void Simulation::set_domain(Vec3 lo, Vec3 hi, const std::string& who,
                            std::array<bool, 3> periodic) {
  if (has_domain_ &&
      (norm2(lo - domain_min_) > 0 || norm2(hi - domain_max_) > 0 || periodic != periodic_))
    throw Error("simulation: '" + who + "' sets a domain that differs from the one '" +
                domain_owner_ + "' set");
  has_domain_ = true;
  domain_min_ = lo;
  domain_max_ = hi;
  periodic_ = periodic;
  domain_owner_ = who;
}

NeighbourGrid& Simulation::grid() {
  if (!grid_) throw Error("simulation: no plugin asked for a neighbour search");
  return *grid_;
}

bool Simulation::finished() const {
  const double eps = 1e-12 * std::max(1.0, settings_.end_time);
  return time_ >= settings_.end_time - eps ||
         (settings_.max_steps >= 0 && step_ >= settings_.max_steps);
}

void Simulation::prepare() {
  if (prepared_) return;
  for (auto& [name, plugin] : plugins_) plugin->setup(*this);
  check_extensions();
  prepared_ = true;
}

void Simulation::check_extensions() const {
  for (const auto& [type, point] : extension_points_) {
    std::string who;
    for (const auto& s : point.subscribers) who += (who.empty() ? "" : ", ") + s.who;
    if (point.owner.empty())
      throw Error("simulation: " + who + " asked to add terms to a pass (" + point.type +
                  ") that no plugin of this scene offers");
    if (int(point.subscribers.size()) > point.max_subscribers)
      throw Error("simulation: " + std::to_string(point.subscribers.size()) + " plugins (" + who +
                  ") add terms to " + point.owner + "'s pass (" + point.type + "), which serves " +
                  std::to_string(point.max_subscribers));
  }
}

std::string Simulation::explain() const {
  const auto list = [](const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? std::string("-") : out;
  };
  std::string out =
      "pipeline (each step: dt, then the stages in order; output work at output "
      "times):\n";
  out += "  time step = min(dt_max, the limits below, time to the next output)\n";
  for (const auto& l : limits_) out += "    limit by " + l.who + "\n";
  for (int st = 0; st < stage_count; ++st) {
    out += std::string("  ") + to_string(Stage(st)) + ":\n";
    const bool grid = st == int(Stage::neighbours) && requested_radius_ > 0;
    bool grid_shown = false;
    if (stages_[st].empty() && !grid) out += "    (nothing)\n";
    for (const auto& w : stages_[st]) {
      if (grid && !w.resize && !grid_shown) {
        out += "    neighbour grid (sorts every column; reads position)\n";
        grid_shown = true;
      }
      out += "    " + w.who + "\n";
      if (!w.access.reads.empty() || !w.access.writes.empty())
        out += "      reads " + list(w.access.reads) + "; writes " + list(w.access.writes) + "\n";
    }
    if (grid && !grid_shown) out += "    neighbour grid (sorts every column; reads position)\n";
  }
  if (!extension_points_.empty()) {
    out += "  extension points (terms added to another plugin's pass):\n";
    for (const auto& [type, point] : extension_points_) {
      std::vector<std::string> who;
      for (const auto& s : point.subscribers) who.push_back(s.who);
      out += "    " + point.owner + " offers " + point.type + ": " +
             (who.empty() ? std::string("no subscriber") : "used by " + list(who)) + "\n";
    }
  }
  out += "  columns:\n";
  for (const auto& f : particles_.fields())
    out += "    " + f.name + " [" + f.unit + "]" + (f.exported ? "" : " (not exported)") + "\n";
  return out;
}

void Simulation::create_grid() {
  if (requested_radius_ <= 0) return;
  if (!has_domain_)
    throw Error(
        "simulation: plugins need a neighbour search, but none set the domain "
        "(a boundary plugin sets it from its container)");
  grid_ = std::make_unique<NeighbourGrid>(*backend_, domain_min_, domain_max_, requested_radius_,
                                          requested_cells_per_radius_, periodic_, requested_skin_);
  // After the work that adds or removes particles (schedule_resize), before the rest.
  auto& works = stages_[int(Stage::neighbours)];
  resizes_before_grid_ =
      std::any_of(works.begin(), works.end(), [](const Scheduled& w) { return w.resize; });
  works.insert(
      std::find_if(works.begin(), works.end(), [](const Scheduled& w) { return !w.resize; }),
      Scheduled{"neighbour grid",
                [](Simulation& s) { s.guard_grid([&] { s.grid_->update(s.particles_); }); },
                {{"position"}, {"every column (sorted by cell)"}}});
}

void Simulation::initialise() {
  if (initialised_) return;
  prepare();
  create_grid();
  // So that the initial output sees sorted, ready particles.
  if (grid_) run_stage(Stage::neighbours);
  initialised_ = true;
  next_output_ = 0.0;
  write_output();
}

namespace {
StateType state_type(FieldType t) {
  switch (t) {
    case FieldType::scalar:
    case FieldType::vec3:
      return state_type_of<Real>();
    case FieldType::integer:
      return StateType::i32;
    case FieldType::real64:
      return StateType::f64;
  }
  return StateType::u8;
}
}  // namespace

State Simulation::save_state() const {
  State s;
  s.put("simulation/time", time_);
  s.put("simulation/dt", dt_);
  s.put("simulation/step", std::int64_t(step_));
  s.put("simulation/next_output", next_output_);
  s.put("simulation/last_output_time", last_output_time_);
  s.put("simulation/outputs_written", std::int64_t(outputs_written_));
  s.put("particles/count", std::int64_t(particles_.size()));
  s.put("particles/next_id", std::int32_t(particles_.next_id()));
  std::vector<unsigned char> bytes;
  for (const FieldInfo& f : particles_.fields()) {
    bytes.resize(element_size(f.type) * std::size_t(particles_.size()));
    particles_.download_raw(f.name, bytes.data());
    s.put_raw("particles/columns/" + f.name, state_type(f.type), std::uint64_t(particles_.size()),
              f.type == FieldType::vec3 ? 3 : 1, bytes.data(), bytes.size());
  }
  if (grid_) {
    State grid;
    grid_->save_state(grid, particles_);
    s.graft("grid", grid);
  }
  for (const auto& [name, plugin] : plugins_) {
    State own;
    plugin->save_state(*this, own);
    s.graft("plugins/" + name, own);
  }
  return s;
}

void Simulation::resume(const State& s) {
  if (initialised_) throw Error("simulation: resume() after the run started");
  prepare();
  create_grid();
  time_ = s.get_one<double>("simulation/time");
  dt_ = s.get_one<double>("simulation/dt");
  step_ = s.get_one<std::int64_t>("simulation/step");
  next_output_ = s.get_one<double>("simulation/next_output");
  last_output_time_ = s.get_one<double>("simulation/last_output_time");
  outputs_written_ = s.get_one<std::int64_t>("simulation/outputs_written");
  const auto count = s.get_one<std::int64_t>("particles/count");
  if (count < 0 || count > max_particles)
    throw Error("checkpoint: " + std::to_string(count) + " particles");
  const State columns = s.subtree("particles/columns");
  for (const auto& [name, entry] : columns.entries())
    if (!particles_.has_field(name))
      throw Error("checkpoint: it holds a column '" + name + "' that this scene does not have");
  particles_.restore_layout(Index(count), s.get_one<std::int32_t>("particles/next_id"));
  for (const FieldInfo& f : particles_.fields()) {
    if (!columns.has(f.name))
      throw Error("checkpoint: it has no column '" + f.name + "', which this scene has");
    const StateEntry& e = columns.entry(f.name);
    if (e.type != state_type(f.type) || e.count != std::uint64_t(count) ||
        e.bytes.size() != element_size(f.type) * std::size_t(count))
      throw Error("checkpoint: column '" + f.name + "' holds " + std::to_string(e.count) + " " +
                  to_string(e.type) + " values, expected " + std::to_string(count) + " " +
                  to_string(state_type(f.type)));
    particles_.upload_raw(f.name, e.bytes.data());
  }
  if (grid_ && s.has("grid/built_size")) grid_->restore_state(s.subtree("grid"), particles_);
  for (auto& [name, plugin] : plugins_) plugin->restore_state(*this, s.subtree("plugins/" + name));
  initialised_ = true;
}

template <class F>
auto Simulation::profiled(const char* group, const std::string& who, F&& f) {
  if (!profiling_) return f();
  const std::string what = std::string(group) + "/" + who;
  auto [it, added] = profile_slot_.try_emplace(what, profile_.size());
  if (added) profile_.push_back({what, 0, 0});
  backend_->synchronize();
  const auto start = std::chrono::steady_clock::now();
  struct Charge {  // also when f throws
    Backend& b;
    WorkTime& w;
    std::chrono::steady_clock::time_point start;
    ~Charge() {
      b.synchronize();
      w.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ++w.calls;
    }
  } charge{*backend_, profile_[it->second], start};
  return f();
}

void Simulation::check_finite() {
  // Positions and velocities as they are now: this covers the grid's deferred check of the
  // positions at its last build too.
  for (const char* name : {"position", "velocity"}) {
    if (!particles_.has_field(name)) continue;
    const Index bad = particles_.first_non_finite(name);
    if (bad >= particles_.size()) continue;
    const Vec3 value = particles_.download<Vec3>(name)[std::size_t(bad)];
    const std::int32_t id = particles_.download(columns::id)[std::size_t(bad)];
    std::ostringstream m;
    m << "step " << step_ << ", t = " << time_ << " s: particle " << bad << " (id " << id
      << ") has a non-finite " << name << " " << to_string(value);
    throw DivergenceError(m.str());
  }
}

template <class F>
void Simulation::guard_grid(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    std::ostringstream m;
    m << "step " << step_ << ", t = " << time_ << " s: " << e.what();
    throw DivergenceError(m.str());
  }
}

void Simulation::run_stage(Stage stage) {
  const auto start = std::chrono::steady_clock::now();
  for (auto& s : stages_[int(stage)]) profiled(to_string(stage), s.who, [&] { s.work(*this); });
  stage_seconds_[int(stage)] +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Simulation::write_output() {
  check_finite();  // no output with a NaN
  run_stage(Stage::output);
  ++outputs_written_;
  last_output_time_ = time_;
  if (settings_.output_interval > 0) {
    while (next_output_ <= time_ * (1 + 1e-12) + 1e-15) next_output_ += settings_.output_interval;
  } else {
    next_output_ = std::numeric_limits<double>::infinity();
  }
}

bool Simulation::advance() {
  if (!initialised_) initialise();
  if (finished()) return false;
  double dt = settings_.dt_max;
  std::string limited_by = "dt_max";
  for (const auto& l : limits_) {
    const double d = profiled("time step", l.who, [&] { return l.limit(*this); });
    if (!(d >= 0)) {
      std::ostringstream m;
      m << "step " << step_ << ", t = " << time_ << " s: time-step limit of '" << l.who << "' is "
        << d << " (not a number or negative)";
      throw DivergenceError(m.str());
    }
    if (d < dt) {
      dt = d;
      limited_by = l.who;
    }
  }
  if (dt < settings_.dt_min) {
    std::ostringstream m;
    m << "step " << step_ << ", t = " << time_ << " s: time step collapsed to " << dt
      << " s, below dt_min = " << settings_.dt_min << " s (limited by '" << limited_by << "')";
    throw DivergenceError(m.str());
  }
  // Land exactly on output times and the end time; a remainder shorter than dt_min is
  // merged into this step rather than taken as a tiny step of its own.
  double target = -1;  // the output or end time this step lands on, if any
  for (double t : {next_output_, settings_.end_time}) {
    const double remaining = t - time_;
    if (remaining > 0 && remaining <= dt + settings_.dt_min) {
      dt = remaining;
      target = t;
    }
  }
  dt_ = dt;
  for (Stage s :
       {Stage::neighbours, Stage::density, Stage::forces, Stage::integrate, Stage::phenomena})
    run_stage(s);
  // With a skin, the check of how far the particles moved since the grid's build, queued
  // behind this step's work for the next step's grid to read (where no resize work moves
  // particles before it; there the grid queues its own).
  if (grid_ && !resizes_before_grid_) grid_->queue_displacement_check(particles_);
  time_ = target >= 0 ? target : time_ + dt;  // exact, so outputs carry their nominal times
  ++step_;
  if (time_ >= next_output_ - settings_.dt_min) write_output();
  if (finished()) finish();
  return !finished();
}

void Simulation::run(const std::function<void(const Simulation&)>& on_step,
                     const std::atomic<bool>* stop) {
  initialise();
  while (!finished()) {
    advance();
    if (on_step) on_step(*this);
    if (stop && stop->load()) break;
  }
  finish();
}

void Simulation::finish(bool write_final) {
  if (!initialised_ || finished_) return;
  finished_ = true;
  if (write_final && last_output_time_ != time_) write_output();
  for (auto& [name, plugin] : plugins_) plugin->finish(*this);
}

std::map<std::string, double> Simulation::measures() const {
  std::map<std::string, double> out;
  for (const auto& [name, plugin] : plugins_) {
    std::map<std::string, double> own;
    plugin->measure(*this, own);
    for (const auto& [key, value] : own) out[name + "." + key] = value;
  }
  return out;
}

const char* version() {
  return SOLVO_VERSION;
}
const char* git_revision() {
  return SOLVO_GIT_REVISION;
}

}  // namespace solvo
