// rigid_bodies: each solid of the scene is a rigid body: mass, centre of mass and inertia
// tensor from its particles' volume masses (Eq. 4), moved by gravity,
// the fluid's pressure on its particles (Akinci 2012 reaction forces, equal and opposite to
// what the fluid receives) and contact with the container (a penalty spring and damper on
// every particle past a wall face), integrated with symplectic Euler and a unit quaternion.
// A solid's `motion` key makes it `fixed` (never moves), `kinematic` (moves with its
// prescribed velocity and angular_velocity, as the paper's spinning bunny) or `dynamic`. When
// dissolution takes particles away, the mass properties are recomputed from those left. Publishes
// each body's spin and centre for the v_w term of dissolution (Eq. 2).
//
// Every step the forces and torques are summed over each body's particles on the backend, in
// one pass over the particles for all bodies (body_motion.kernels.inl), the host integrates
// the bodies (Eigen) from one record per body, and the backend moves the particles. The particle
// columns come to the host only when a body lost particles (mass properties, splitting).
//
// When particles dissolve, a body whose particles no longer form one connected part splits:
// each part but the largest becomes a body of its own (region growing by union-find on the
// neighbour grid), with the parent's motion at its centre.
//
// Bodies touch through their particles: particles of two bodies closer than the contact
// distance (the larger solid spacing) push each other apart with a spring and damper on
// their reduced mass (body_contact.kernels.inl, on the backend), summed into each body's
// force and torque like the fluid's.
//
// | key               | type   | default        | unit    | doc                                |
// |-------------------|--------|----------------|---------|------------------------------------|
// | gravity           | vec3   | [0, -9.81, 0]  | m/s^2   | gravitational acceleration         |
// | contact_stiffness | real   | 1e6            | 1/s^2   | wall spring per unit particle mass |
// | contact_damping   | real   | 2000           | 1/s     | wall damper per unit particle mass |
// | body_contact      | bool   | true           |         | contact between bodies             |
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "body_contact_kernels.hpp"
#include "body_motion_kernels.hpp"
#include "solvo/buffer.hpp"
#include "solvo/connected_components.hpp"
#include "solvo/geometry/solid_set.hpp"
#include "solvo/phase.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/sph/columns.hpp"
#include "solvo/sph/phase_change.hpp"
#include "solvo/sph/rigid_contracts.hpp"

namespace solvo::rigid_bodies {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

enum class Motion { fixed, kinematic, dynamic };

struct Body {
  Motion motion = Motion::dynamic;
  double mass = 0;
  Vector3d centre = Vector3d::Zero();   ///< of mass, world frame
  Matrix3d inertia = Matrix3d::Zero();  ///< about the centre, body frame
  Quaterniond q = Quaterniond::Identity();
  Vector3d v = Vector3d::Zero(), omega = Vector3d::Zero();
  std::int64_t count = 0;  ///< particles the mass properties were computed from
  double spacing = 0;      ///< of its particles: each is a cube of this edge (own inertia)
};

inline Vector3d eig(Vec3 a) {
  return {double(a.x), double(a.y), double(a.z)};
}
inline Vec3 vec(const Vector3d& a) {
  return {Real(a.x()), Real(a.y()), Real(a.z())};
}

class RigidBodies final : public Plugin {
 public:
  static constexpr const char* doc =
      "solids as rigid bodies (fixed, kinematic or dynamic) moved by gravity, the fluid and "
      "wall contact";
  static void declare(Schema& s) {
    s.vec3("gravity", std::array<double, 3>{0, -9.81, 0}, "m/s^2", "gravitational acceleration");
    s.real("contact_stiffness", 1e6, "1/s^2",
           "contact spring per unit particle mass (walls) or reduced mass (between bodies)")
        .positive();
    s.real("contact_damping", 2000.0, "1/s",
           "contact damper per unit particle mass (walls) or reduced mass (between bodies)")
        .at_least(0);
    s.boolean("body_contact", true,
              "contact between bodies: particles of two bodies closer than the larger solid "
              "spacing repel (penalty spring and damper)");
    s.boolean("split", true,
              "when particles dissolve, split bodies into their connected parts (region "
              "growing, paper 6.1), each a rigid body of its own");
    s.real("link_factor", 1.5, "1", "particles closer than this many solid spacings are connected")
        .range(1.01, 3);
  }
  explicit RigidBodies(const Parameters& p)
      : gravity_(eig(p.vec3("gravity"))),
        stiffness_(p.real("contact_stiffness")),
        damping_(p.real("contact_damping")),
        link_factor_(p.real("link_factor")),
        split_(p.boolean("split")),
        body_contact_(p.boolean("body_contact")) {}

  void setup(Simulation& sim) override {
    const auto* solids = sim.shared<geometry::SolidSet>();
    if (!solids || solids->solids.empty())
      throw Error("rigid_bodies: the scene has no solids (add a 'solids:' section)");
    const std::size_t n = solids->solids.size();
    bodies_.resize(n);
    for (std::size_t b = 0; b < n; ++b) {
      const auto& info = solids->solids[b];
      bodies_[b].motion = info.motion == "fixed"       ? Motion::fixed
                          : info.motion == "kinematic" ? Motion::kinematic
                                                       : Motion::dynamic;
      bodies_[b].spacing = info.spacing;
      if (bodies_[b].motion != Motion::fixed) {
        bodies_[b].v = eig(info.velocity);
        bodies_[b].omega = eig(info.angular_velocity);
      }
    }
    if (const auto* box = sim.shared<sph::ContainerBox>()) box_ = *box;
    // A body's frame and centre of mass do not wrap around a periodic domain.
    for (int a = 0; a < 3; ++a)
      if (sim.periodic(a))
        for (std::size_t b = 0; b < bodies_.size(); ++b)
          if (bodies_[b].motion != Motion::fixed)
            throw Error("rigid_bodies: solid '" + solids->solids[b].name +
                        "' moves (motion: " + solids->solids[b].motion +
                        "), but the domain is periodic along " + std::string(1, "xyz"[a]) +
                        ": moving bodies need a closed box; fixed solids may stay");
    ParticleSet& ps = sim.particles();
    ps.add_field(sph::columns::body_offset, "m", false, "position in its body's frame");
    ps.add_field(sph::columns::boundary_force, "N", true, "force of the fluid on a particle");
    sim.share(sph::ReactionForcesWanted{});
    Columns c = download(ps);
    update_mass_properties(ps, c, true);
    parent_.assign(bodies_.size(), -1);
    double spacing = 0;
    for (const auto& info : solids->solids) spacing = std::max(spacing, info.spacing);
    if (split_) {
      link_ = link_factor_ * spacing;
      sim.request_neighbours(Real(link_));
    }
    // Contact between bodies matters once one of two or more bodies moves (or splits).
    const bool moving = std::any_of(bodies_.begin(), bodies_.end(),
                                    [](const Body& b) { return b.motion != Motion::fixed; });
    if (body_contact_ && moving && (n > 1 || split_)) {
      contact_distance_ = spacing;
      sim.request_neighbours(Real(contact_distance_));
    }
    publish(sim);
    sim.schedule(Stage::integrate, "rigid_bodies", [this](Simulation& s) { step(s); },
                 {{"phase", "body", "origin", "boundary_force", "volume_mass", "body_offset"},
                  {"position", "velocity", "body"}});
  }

  /// Every body: motion, particle count and its 23 numbers (mass, spacing, centre, v, omega,
  /// quaternion w x y z, inertia row by row).
  void save_state(const Simulation&, State& state) const override {
    std::vector<std::int32_t> motion;
    std::vector<std::int64_t> count;
    std::vector<double> values;
    for (const Body& b : bodies_) {
      motion.push_back(std::int32_t(b.motion));
      count.push_back(b.count);
      values.insert(values.end(), {b.mass, b.spacing});
      for (const Vector3d* v : {&b.centre, &b.v, &b.omega})
        values.insert(values.end(), {v->x(), v->y(), v->z()});
      values.insert(values.end(), {b.q.w(), b.q.x(), b.q.y(), b.q.z()});
      for (int k = 0; k < 9; ++k) values.push_back(b.inertia(k / 3, k % 3));
    }
    state.put("motion", motion);
    state.put("count", count);
    state.put("values", values);
  }
  void restore_state(Simulation& sim, const State& state) override {
    const auto motion = state.get<std::int32_t>("motion");
    const auto count = state.get<std::int64_t>("count");
    const auto values = state.get<double>("values");
    constexpr std::size_t per_body = 2 + 9 + 4 + 9;
    if (count.size() != motion.size() || values.size() != per_body * motion.size() ||
        motion.size() < bodies_.size())
      throw Error("rigid_bodies: the checkpoint's bodies do not fit this scene's solids");
    bodies_.resize(motion.size());
    for (std::size_t i = 0; i < motion.size(); ++i) {
      Body& b = bodies_[i];
      const double* v = values.data() + per_body * i;
      b.motion = Motion(motion[i]);
      b.count = count[i];
      b.mass = v[0];
      b.spacing = v[1];
      b.centre = {v[2], v[3], v[4]};
      b.v = {v[5], v[6], v[7]};
      b.omega = {v[8], v[9], v[10]};
      b.q = Quaterniond(v[11], v[12], v[13], v[14]);
      for (int k = 0; k < 9; ++k) b.inertia(k / 3, k % 3) = v[15 + k];
    }
    parent_.assign(bodies_.size(), -1);
    publish(sim);
  }

 private:
  /// The columns a step reads, on the host, each downloaded once per step.
  struct Columns {
    std::vector<Vec3> x, offsets;
    std::vector<std::int32_t> body, phase;
    std::vector<Real> m;
  };
  static Columns download(const ParticleSet& ps) {
    return {ps.download(columns::position), ps.download(sph::columns::body_offset),
            ps.download(columns::body), ps.download(columns::phase),
            ps.download(sph::columns::volume_mass)};
  }

  /// Mass, centre and body-frame inertia from the bodies' remaining particles; offsets in
  /// the body frame (in `c` and on the backend). `all`: every body; else only those whose
  /// particle count changed.
  bool update_mass_properties(ParticleSet& ps, Columns& c, bool all) {
    const auto& x = c.x;
    const auto& body = c.body;
    const auto& phase = c.phase;
    const auto& m = c.m;
    std::vector<std::int64_t> count(bodies_.size(), 0);
    for (std::size_t i = 0; i < x.size(); ++i)
      if (phase[i] == phase::solid && body[i] >= 0) ++count[std::size_t(body[i])];
    std::vector<char> redo(bodies_.size(), 0);
    bool any = false;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      redo[b] = all || count[b] != bodies_[b].count;
      any = any || redo[b];
    }
    if (!any) return false;
    std::vector<double> mass(bodies_.size(), 0);
    std::vector<Vector3d> moment(bodies_.size(), Vector3d::Zero());
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (phase[i] != phase::solid || body[i] < 0 || !redo[std::size_t(body[i])]) continue;
      mass[std::size_t(body[i])] += double(m[i]);
      moment[std::size_t(body[i])] += double(m[i]) * eig(x[i]);
    }
    std::vector<Matrix3d> inertia(bodies_.size(), Matrix3d::Zero());
    auto& offsets = c.offsets;
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      if (redo[b] && mass[b] > 0) bodies_[b].centre = moment[b] / mass[b];
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (phase[i] != phase::solid || body[i] < 0 || !redo[std::size_t(body[i])]) continue;
      Body& B = bodies_[std::size_t(body[i])];
      const Vector3d r = B.q.conjugate() * (eig(x[i]) - B.centre);  // body frame
      offsets[i] = vec(r);
      // The point's parallel-axis term plus its own, a cube of edge s (m s^2 / 6): the
      // tensor stays invertible for parts of one or two particles left by dissolution.
      inertia[std::size_t(body[i])] +=
          double(m[i]) * ((r.squaredNorm() + B.spacing * B.spacing / 6) * Matrix3d::Identity() -
                          r * r.transpose());
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (!redo[b]) continue;
      bodies_[b].mass = mass[b];
      bodies_[b].inertia = inertia[b];
      bodies_[b].count = count[b];
      if (count[b] == 0) {
        // Dissolved completely: the id stays (ids index the bodies) but the body is gone,
        // at rest and fixed, with no spin to publish.
        bodies_[b].motion = Motion::fixed;
        bodies_[b].v = bodies_[b].omega = Vector3d::Zero();
      }
    }
    ps.upload(sph::columns::body_offset, offsets);
    return true;
  }

  /// Region growing (paper 6.1): the connected parts of every body; each part but the
  /// largest becomes a new body with the parent's motion, moving with the parent's velocity
  /// at its centre (v + omega x (c_part - c)). Runs before the bodies move this step, when
  /// solid particles sit where the neighbour grid sorted them.
  void split_bodies(Simulation& sim, Columns& c) {
    ParticleSet& ps = sim.particles();
    auto& body = c.body;
    const auto& phase = c.phase;
    // The labelling's groups: the body id of solid particles, -1 for the rest.
    std::vector<std::int32_t> group(body.size());
    for (std::size_t i = 0; i < group.size(); ++i)
      group[i] = phase[i] == phase::solid ? body[i] : -1;
    const Buffer<std::int32_t> groups(sim.backend(), group);
    Buffer<Index> labels(sim.backend(), ps.size());
    // The links are found once: a body's particles keep their distances, and bodies only
    // lose particles and split (connected_components.hpp).
    if (!links_)
      links_ =
          std::make_unique<LinkGraph>(sim.backend(), sim.grid().view(), ps.field(columns::position),
                                      groups.view(), ps.field(columns::id), Real(link_));
    connected_components(sim.backend(), *links_, groups.view(), ps.field(columns::id),
                         labels.view());
    const auto label = labels.to_host();
    // Particles per component, per body.
    std::vector<std::map<Index, std::int64_t>> parts(bodies_.size());
    for (std::size_t i = 0; i < body.size(); ++i)
      if (phase[i] == phase::solid && body[i] >= 0) ++parts[std::size_t(body[i])][label[i]];
    std::map<Index, std::int32_t> new_id;  // component label -> new body id
    for (std::size_t b = 0; b < parts.size(); ++b) {
      if (parts[b].size() < 2) continue;
      Index keep = parts[b].begin()->first;
      for (const auto& [l, n] : parts[b])
        if (n > parts[b][keep]) keep = l;
      for (const auto& [l, n] : parts[b]) {
        if (l == keep) continue;
        new_id[l] = std::int32_t(bodies_.size());
        Body child = bodies_[b];
        child.count = -1;  // mass properties to compute
        parent_.push_back(int(b));
        bodies_.push_back(child);
      }
    }
    if (new_id.empty()) return;
    for (std::size_t i = 0; i < body.size(); ++i)
      if (phase[i] == phase::solid && body[i] >= 0)
        if (auto it = new_id.find(label[i]); it != new_id.end()) body[i] = it->second;
    ps.upload(columns::body, body);
    if (const auto* changed = sim.shared<sph::SolidsChanged>())  // new bodies: new Psi
      sim.backend().copy_from_host(
          changed->flag, std::vector<Index>{sph::SolidsChanged::all}.data(), sizeof(Index));
    std::vector<Vector3d> old_centre;
    for (const auto& b : bodies_) old_centre.push_back(b.centre);
    update_mass_properties(ps, c, true);
    // Parts, the one that keeps the parent's id too, move on with the parent's rigid
    // motion taken at their new centres: v + omega x (c_part - c_parent).
    std::vector<Vector3d> parent_v;
    for (const auto& b : bodies_) parent_v.push_back(b.v);
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const int p = parent_[b] >= 0 ? parent_[b] : int(b);
      const bool split_part =
          parent_[b] >= 0 || std::find(parent_.begin(), parent_.end(), int(b)) != parent_.end();
      if (!split_part) continue;
      bodies_[b].v = parent_v[std::size_t(p)] + bodies_[std::size_t(p)].omega.cross(
                                                    bodies_[b].centre - old_centre[std::size_t(p)]);
    }
    std::fill(parent_.begin(), parent_.end(), -1);
  }

  void step(Simulation& sim) {
    ParticleSet& ps = sim.particles();
    std::vector<Loads> loads = gather_loads(sim);
    // Particles left a body (dissolution): its mass properties, and its parts, anew.
    bool changed = false;
    for (std::size_t b = 0; b < bodies_.size(); ++b) changed |= loads[b].count != bodies_[b].count;
    if (changed) {
      Columns c = download(ps);
      if (update_mass_properties(ps, c, false) && split_) split_bodies(sim, c);
      loads = gather_loads(sim);
    }
    const double dt = sim.dt();
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      Body& B = bodies_[b];
      if (B.motion == Motion::fixed || B.mass <= 0) continue;
      if (B.motion == Motion::dynamic) {
        const Vector3d F(loads[b].fx, loads[b].fy, loads[b].fz);
        const Vector3d T(loads[b].tx, loads[b].ty, loads[b].tz);
        // Symplectic Euler: velocities from the forces, then positions from the velocities.
        B.v += dt * F / B.mass;
        const Matrix3d R = B.q.toRotationMatrix();
        const Matrix3d I_world = R * B.inertia * R.transpose();
        const Vector3d L = I_world * B.omega;  // gyroscopic term from the angular momentum
        B.omega += dt * I_world.inverse() * (T - B.omega.cross(L));
      }
      B.centre += dt * B.v;
      const double angle = B.omega.norm() * dt;
      if (angle > 0)
        B.q = (Quaterniond(Eigen::AngleAxisd(angle, B.omega.normalized())) * B.q).normalized();
    }
    move_particles(sim);
    publish(sim);
  }

  /// Each body's loads (body_loads), summed on the backend in one pass over the particles,
  /// one record per body read back.
  std::vector<Loads> gather_loads(Simulation& sim) {
    ParticleSet& ps = sim.particles();
    const LoadViews v{ps.field(columns::position).data,
                      ps.field(columns::velocity).data,
                      ps.field(sph::columns::boundary_force).data,
                      contact_forces(sim),
                      ps.field(columns::phase).data,
                      ps.field(columns::body).data,
                      ps.field(sph::columns::volume_mass).data,
                      ps.size()};
    WallContact wall{false, false, {0, 0, 0}, {0, 0, 0}, stiffness_, damping_};
    if (box_) wall = {true, box_->open_top, box_->lo, box_->hi, stiffness_, damping_};
    const Point g{gravity_.x(), gravity_.y(), gravity_.z()};
    Backend& b = sim.backend();
    const auto bodies = std::int32_t(bodies_.size());
    std::vector<Point> centres(bodies_.size());
    for (std::size_t k = 0; k < bodies_.size(); ++k)
      centres[k] = {bodies_[k].centre.x(), bodies_[k].centre.y(), bodies_[k].centre.z()};
    centres_.upload(b, centres);
    key_.resize(b, v.n);
    order_.resize(b, v.n);
    segment_start_.resize(b, Index(bodies) + 2);
    for (int level = 0; level < 2; ++level) {
      tile_start_[level].resize(b, Index(bodies) + 1);
      tile_loads_[level].resize(b, load_tiles_at_most(v.n, bodies));
    }
    loads_.resize(b, Index(bodies));
    const LoadWork work{key_.data(),
                        order_.data(),
                        segment_start_.data(),
                        {tile_start_[0].data(), tile_start_[1].data()},
                        {tile_loads_[0].data(), tile_loads_[1].data()}};
    SOLVO_RUN_KERNEL(b, body_loads, v, wall, g, centres_.data(), bodies, work, loads_.data());
    std::vector<Loads> loads = loads_.to_host();
    for (std::size_t k = 0; k < bodies_.size(); ++k)
      if (bodies_[k].count == 0) loads[k] = Loads{0, 0, 0, 0, 0, 0, 0};  // dissolved: for good
    return loads;
  }

  /// Every solid particle where its body is now (body_move).
  void move_particles(Simulation& sim) {
    std::vector<BodyState> states(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const Body& B = bodies_[b];
      const Matrix3d R = B.q.toRotationMatrix();
      for (int k = 0; k < 9; ++k) states[b].rotation[k] = Real(R(k / 3, k % 3));
      states[b].centre = vec(B.centre);
      states[b].velocity = vec(B.v);
      states[b].omega = vec(B.omega);
    }
    states_.upload(sim.backend(), states);
    ParticleSet& ps = sim.particles();
    const MoveViews v{ps.field(columns::position).data,
                      ps.field(columns::velocity).data,
                      ps.field(sph::columns::body_offset).data,
                      ps.field(columns::phase).data,
                      ps.field(columns::body).data,
                      ps.size()};
    SOLVO_RUN_KERNEL(sim.backend(), body_move, v, states_.data(), std::int32_t(bodies_.size()));
  }

  /// Contact forces between bodies on every particle, on the backend; null when no two
  /// bodies touch (or cannot).
  const Vec3* contact_forces(Simulation& sim) {
    if (contact_distance_ <= 0 || bodies_.size() < 2) return nullptr;
    ParticleSet& ps = sim.particles();
    contact_force_.resize(sim.backend(), ps.size());
    const ContactViews v{ps.field(columns::position).data,
                         ps.field(columns::velocity).data,
                         ps.field(columns::phase).data,
                         ps.field(columns::body).data,
                         ps.field(sph::columns::volume_mass).data,
                         contact_force_.data(),
                         ps.size()};
    const ContactSettings s{Real(contact_distance_), Real(stiffness_), Real(damping_)};
    const Index touching = SOLVO_RUN_KERNEL(sim.backend(), body_contact, sim.grid().view(), v, s);
    return touching == 0 ? nullptr : contact_force_.data();
  }

  void publish(Simulation& sim) const {
    sph::BodyMotionSet motion;
    for (const auto& b : bodies_) {
      motion.omega.push_back(vec(b.omega));
      motion.centre.push_back(vec(b.centre));
    }
    sim.share(motion);
  }

  Vector3d gravity_;
  double stiffness_, damping_;
  double link_factor_;
  std::optional<sph::ContainerBox> box_;
  std::vector<Body> bodies_;
  std::vector<int> parent_;  ///< by body: the body it split from this step, or -1
  bool split_;
  bool body_contact_;
  double link_ = 0;
  std::unique_ptr<LinkGraph> links_;  ///< built at the first split check
  double contact_distance_ = 0;       ///< 0: no contact between bodies
  Buffer<Vec3> contact_force_;
  // body_loads' memory, kept from step to step.
  Buffer<Point> centres_;
  Buffer<std::uint32_t> key_;
  Buffer<Index> order_, segment_start_, tile_start_[2];
  Buffer<Loads> tile_loads_[2];
  Buffer<Loads> loads_;
  Buffer<BodyState> states_;
};

}  // namespace solvo::rigid_bodies

SOLVO_REGISTER_PLUGIN(rigid, rigid_bodies, solvo::rigid_bodies::RigidBodies)
