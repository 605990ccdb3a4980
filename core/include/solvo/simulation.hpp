#pragma once
// The simulation loop: a fixed pipeline of stages over one particle set. Plugins put
// their work into stages in setup(); within a stage, work runs in the order it was
// scheduled (scene order). Each step:
//   dt = min(dt_max, every plugin's time-step limit, time to the next output, time to end)
//   neighbours -> density -> forces -> integrate -> phenomena, then time += dt,
//   then output when an output time is reached (and at t = 0 and at the end).
// A time step below dt_min stops the run with a DivergenceError naming the plugin that
// limited it.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <vector>

#include "solvo/backend.hpp"
#include "solvo/neighbour_grid.hpp"
#include "solvo/particle_set.hpp"
#include "solvo/plugin.hpp"
#include "solvo/state.hpp"

namespace solvo {

enum class Stage { neighbours, density, forces, integrate, phenomena, output };
constexpr int stage_count = 6;
const char* to_string(Stage stage);

struct TimeSettings {
  double end_time = 1.0;         ///< s
  double dt_max = 1e-3;          ///< s, upper bound of the time step
  double dt_min = 1e-9;          ///< s, below this the run is declared diverged
  double output_interval = 0.0;  ///< s; 0 writes only the first and last state
  std::int64_t max_steps = -1;   ///< stop after this many steps; -1: no limit
};

/// What output plugins need to know about the run.
struct RunInfo {
  std::string output_folder = ".";  ///< exists before setup() is called
  std::string scene_path;           ///< empty for built-in scenes
  std::string scene_text;           ///< the scene as given, for provenance
};

/// solvo's version and the git revision it was built from ("unknown" outside git).
const char* version();
const char* git_revision();

class Simulation {
 public:
  Simulation(Backend& backend, TimeSettings settings);
  ~Simulation();

  Backend& backend() const { return *backend_; }
  ParticleSet& particles() { return particles_; }
  const ParticleSet& particles() const { return particles_; }
  const TimeSettings& settings() const { return settings_; }
  const RunInfo& run_info() const { return run_info_; }
  void set_run_info(RunInfo info) { run_info_ = std::move(info); }

  double time() const { return time_; }
  double dt() const { return dt_; }
  std::int64_t step() const { return step_; }
  bool finished() const;

  void add_plugin(const std::string& name, std::unique_ptr<Plugin> plugin);

  using Work = std::function<void(Simulation&)>;
  /// The particle columns a work reads and writes, for `solvo run --explain` (a declaration:
  /// nothing enforces it).
  struct Access {
    std::vector<std::string> reads, writes;
  };
  /// Runs `work` every step in `stage` (output work: at every output time).
  void schedule(Stage stage, const std::string& who, Work work, Access access = {});
  /// Runs `work` every step at the start of the neighbours stage, before the neighbour grid is
  /// rebuilt: the place for work that adds or removes particles (ParticleSet::append, remove),
  /// which invalidates the grid of the step before. The build that follows sorts the new set,
  /// so every pass of the step sees a valid grid. Also run once in initialise().
  void schedule_resize(const std::string& who, Work work, Access access = {});
  /// Adds a bound on the time step (CFL, force condition, ...), evaluated every step.
  void limit_time_step(const std::string& who, std::function<double(const Simulation&)> limit);

  /// Asks for neighbour search within `support_radius` (the largest request wins). The grid
  /// is created at the end of initialise(), over the domain a plugin set, and rebuilt in the
  /// neighbours stage every step (which sorts the particle set).
  /// `cells_per_radius` 2 halves the cells (faster neighbour loops for SPH sums, a costlier
  /// build); the largest request wins. With a `skin` (metres; the largest request wins) the
  /// grid is rebuilt only when some particle has moved skin / 2 since its last build
  /// (NeighbourGrid::update): particle indices then hold across steps until the grid's
  /// generation() changes.
  void request_neighbours(Real support_radius, int cells_per_radius = 1, Real skin = 0);
  /// Sets the simulation domain (the container). A second, different domain is an error.
  /// Along `periodic` axes the domain repeats (a channel): the neighbour grid wraps there.
  void set_domain(Vec3 domain_min, Vec3 domain_max, const std::string& who,
                  std::array<bool, 3> periodic = {false, false, false});
  /// Whether the domain repeats along an axis (0 x, 1 y, 2 z).
  bool periodic(int axis) const { return periodic_[std::size_t(axis)]; }
  bool has_domain() const { return has_domain_; }
  Vec3 domain_min() const { return domain_min_; }
  Vec3 domain_max() const { return domain_max_; }
  /// The fluid's initial particle spacing, for plugins that sample at the same resolution
  /// (boundaries); 0 until a fluid plugin sets it.
  double particle_spacing() const { return particle_spacing_; }
  void set_particle_spacing(double spacing) { particle_spacing_ = spacing; }
  /// Facts one plugin publishes for others, by type (e.g. the fluid's SPH settings, which
  /// boundary and dissolution plugins must use too). share() replaces; shared() is null
  /// when nobody published a T.
  template <class T>
  void share(const T& value) {
    shared_[std::type_index(typeid(T))] = std::make_shared<T>(value);
  }
  template <class T>
  const T* shared() const {
    auto it = shared_.find(std::type_index(typeid(T)));
    return it == shared_.end() ? nullptr : static_cast<const T*>(it->second.get());
  }
  /// Extension points: a pass of one plugin that others add their terms to (the fluid's
  /// force pass sums Eq. 2 for dissolution and Akinci 2013's normals and forces). The owner
  /// offers point T in setup(), with how many subscribers its pass serves; a plugin
  /// subscribes with its request (extend); the owner reads the requests when its pass runs.
  /// initialise() checks that every request has an offer and that no offer has more
  /// subscribers than it serves, so no request silently replaces another. T names itself in
  /// a `static constexpr const char* extension_name`.
  template <class T>
  void offer_extension(const std::string& owner, int max_subscribers = 1) {
    auto& point = extension_points_[std::type_index(typeid(T))];
    point.owner = owner;
    point.type = T::extension_name;
    point.max_subscribers = max_subscribers;
  }
  template <class T>
  bool extension_offered() const {
    auto it = extension_points_.find(std::type_index(typeid(T)));
    return it != extension_points_.end() && !it->second.owner.empty();
  }
  template <class T>
  void extend(const std::string& who, const T& request) {
    auto& point = extension_points_[std::type_index(typeid(T))];
    point.type = T::extension_name;
    point.subscribers.push_back({who, std::make_shared<T>(request)});
  }
  /// The requests for point T, in the order they were made.
  template <class T>
  std::vector<const T*> extensions() const {
    std::vector<const T*> out;
    auto it = extension_points_.find(std::type_index(typeid(T)));
    if (it != extension_points_.end())
      for (const auto& s : it->second.subscribers)
        out.push_back(static_cast<const T*>(s.request.get()));
    return out;
  }

  /// Sets up every plugin in order (their setup()) and checks the extension points, without
  /// building the grid or writing anything; initialise() calls it first.
  void prepare();
  /// The pipeline, as `solvo run --explain` prints it: each stage's work in order with the
  /// columns it declared, the time-step limits, the extension points and their subscribers.
  std::string explain() const;

  /// The grid after initialise(), or nullptr when no plugin asked for one.
  NeighbourGrid* neighbour_grid() { return grid_.get(); }
  const NeighbourGrid* neighbour_grid() const { return grid_.get(); }
  /// The grid; an error when no plugin asked for neighbours.
  NeighbourGrid& grid();

  /// Sets up every plugin in order and writes the initial output.
  void initialise();
  /// The whole state of the run between two steps, as a checkpoint holds it: time, step,
  /// output schedule, every particle column (exported or not) and every plugin's
  /// save_state under "plugins/<name>/".
  State save_state() const;
  /// In place of initialise(): sets up every plugin, restores `state` (save_state's, from a
  /// run of the same scene) and calls every plugin's restore_state; writes no output. The
  /// run then continues as the saved one would have, bit for bit on the same backend and
  /// thread count.
  void resume(const State& state);
  /// Advances one step; returns false once the run is finished.
  bool advance();
  /// Runs to the end (or until *stop becomes true), calling on_step after every step.
  void run(const std::function<void(const Simulation&)>& on_step = {},
           const std::atomic<bool>* stop = nullptr);
  /// Writes the final output if the last step was not an output time (unless
  /// `write_final` is false, as after a divergence), then calls every plugin's finish();
  /// idempotent.
  void finish(bool write_final = true);
  /// Wall seconds spent in each stage so far (index: Stage). On CUDA, asynchronous work
  /// is counted in the stage that waits for it.
  const double* stage_seconds() const { return stage_seconds_; }
  /// How many times the neighbour grid was built (every step, unless a skin lets it be
  /// reused: request_neighbours).
  std::int64_t grid_builds() const { return grid_ ? std::int64_t(grid_->generation()) : 0; }

  /// Profiling: when on, the backend is synchronised after every scheduled work and every
  /// time-step limit, so that each is charged its own device time (slower: for finding
  /// where the time goes, not for production runs).
  void set_profiling(bool on) { profiling_ = on; }
  struct WorkTime {
    std::string what;  ///< "stage/who", or "time step/who" for a limit
    double seconds = 0;
    std::int64_t calls = 0;
  };
  /// Seconds per scheduled work and limit so far (empty unless profiling), in pipeline order.
  const std::vector<WorkTime>& profile() const { return profile_; }
  /// Every plugin's measure(), as "<plugin>.<name>" -> value.
  std::map<std::string, double> measures() const;
  /// A warning of a plugin about its input (a layer that holds no particle, ...): passed to
  /// the sink (the app's log; stderr when none is set) and kept for warnings().
  void warn(const std::string& message);
  void set_warning_sink(std::function<void(const std::string&)> sink) {
    warning_sink_ = std::move(sink);
  }
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Number of outputs written so far (the initial state included).
  std::int64_t outputs_written() const { return outputs_written_; }

 private:
  struct Scheduled {
    std::string who;
    Work work;
    Access access;
    bool resize = false;  ///< schedule_resize(): before the grid build
  };
  struct Subscriber {
    std::string who;
    std::shared_ptr<void> request;
  };
  struct ExtensionPoint {
    std::string owner;  ///< empty: requested, but nobody offers it
    std::string type;
    int max_subscribers = 1;
    std::vector<Subscriber> subscribers;
  };
  void check_extensions() const;
  struct Limit {
    std::string who;
    std::function<double(const Simulation&)> limit;
  };
  void run_stage(Stage stage);
  /// Before an output: a non-finite position or velocity is a divergence.
  void check_finite();
  /// Runs f (a grid build or check); its error (a non-finite position) is a divergence.
  template <class F>
  void guard_grid(F&& f);
  /// Runs f; when profiling, synchronised and charged to "<group>/<who>".
  template <class F>
  auto profiled(const char* group, const std::string& who, F&& f);
  void write_output();
  /// Creates the neighbour grid a plugin asked for and schedules its build.
  void create_grid();

  Backend* backend_;
  TimeSettings settings_;
  RunInfo run_info_;
  ParticleSet particles_;
  std::vector<std::pair<std::string, std::unique_ptr<Plugin>>> plugins_;
  std::vector<Scheduled> stages_[stage_count];
  std::vector<Limit> limits_;
  std::unique_ptr<NeighbourGrid> grid_;
  std::map<std::type_index, std::shared_ptr<void>> shared_;
  std::map<std::type_index, ExtensionPoint> extension_points_;
  bool prepared_ = false;
  Real requested_radius_ = 0;
  int requested_cells_per_radius_ = 1;
  Real requested_skin_ = 0;
  bool resizes_before_grid_ = false;  ///< resize works run (and may move particles) before it
  double particle_spacing_ = 0;
  bool has_domain_ = false;
  Vec3 domain_min_{}, domain_max_{};
  std::array<bool, 3> periodic_{false, false, false};
  std::string domain_owner_;
  std::function<void(const std::string&)> warning_sink_;
  std::vector<std::string> warnings_;
  double time_ = 0.0;
  double dt_ = 0.0;
  std::int64_t step_ = 0;
  double next_output_ = 0.0;
  double last_output_time_ = -1.0;
  std::int64_t outputs_written_ = 0;
  double stage_seconds_[stage_count] = {};
  bool profiling_ = false;
  std::vector<WorkTime> profile_;
  std::map<std::string, std::size_t> profile_slot_;
  bool initialised_ = false;
  bool finished_ = false;
};

}  // namespace solvo
