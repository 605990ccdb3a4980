#include "sample.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "run.hpp"
#include "shape_yaml.hpp"
#include "solvo/atomic_file.hpp"
#include "solvo/geometry/sampling_metrics.hpp"
#include "solvo/geometry/solid_sampling.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "yaml_source.hpp"

namespace solvo::app {

namespace fs = std::filesystem;

namespace {

/// Puts the samples into the particle set at setup, so that the writers see them.
class Samples final : public Plugin {
 public:
  explicit Samples(const geometry::SampledSolid& s) : solid_(s) {}
  void setup(Simulation& sim) override {
    ParticleSet& ps = sim.particles();
    const std::size_t n = solid_.positions.size();
    geometry::append_solid(ps, solid_, 0, {0, 0, 0});
    ps.add_field<Real>("signed_distance", "m", true, "distance to the surface, negative inside");
    const geometry::SdfView v = solid_.sdf.host_view();
    std::vector<Real> d(n);
    for (std::size_t i = 0; i < n; ++i) d[i] = v.distance(solid_.positions[i]);
    ps.upload("signed_distance", d);
  }

 private:
  const geometry::SampledSolid& solid_;
};

geometry::ShapePtr shape_from_argument(const std::string& arg, std::vector<std::string>& notes) {
  Diagnostics errors;
  std::error_code ec;
  YAML::Node node;
  ShapeContext ctx;
  ctx.base_dir = fs::current_path().string();
  const std::string ext = fs::path(arg).extension().string();
  if (fs::is_regular_file(arg, ec) && (ext == ".yaml" || ext == ".yml")) {
    ctx.file = arg;
    ctx.base_dir = fs::absolute(arg).parent_path().string();
    try {
      node = YAML::LoadFile(arg);
    } catch (const YAML::ParserException& e) {
      errors.error(arg + ":" + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg);
      errors.throw_if_any();
    }
  } else if (fs::is_regular_file(arg, ec) ||
             (arg.find_first_of("{:") == std::string::npos &&
              (!ext.empty() || arg.find('/') != std::string::npos))) {
    ctx.file = "SHAPE";
    node = YAML::Node(YAML::NodeType::Map);
    node["type"] = "mesh";
    node["file"] = arg;
  } else {
    ctx.file = "SHAPE";
    try {
      node = YAML::Load(arg);
    } catch (const YAML::ParserException& e) {
      errors.error("SHAPE",
                   "neither a file nor a shape ('sphere', '{type: box, size: [1, 1, "
                   "1]}'): " +
                       e.msg);
      errors.throw_if_any();
    }
  }
  if (!check_tree(node, ctx.file, errors)) errors.throw_if_any();
  auto shape = read_shape(node, "shape", ctx, errors, notes);
  errors.throw_if_any();
  return shape;
}

std::unique_ptr<Plugin> make_plugin(PluginKind kind, const std::string& name,
                                    const std::map<std::string, std::string>& values,
                                    const std::string& location) {
  const PluginInfo& info = Registry::instance().get(kind, name);
  Diagnostics errors;
  Parameters p =
      Parameters::bind("plugin '" + name + "'", info.schema, MapSource(values, location), errors);
  errors.throw_if_any();
  try {
    return info.create(p);
  } catch (const Error& e) {
    throw InputError({{location, e.what()}}, e.what());
  }
}

}  // namespace

int sample_shape(const SampleOptions& o) {
  if ((o.spacing > 0) == (o.count > 0))
    throw InputError({{"solvo sample", "give exactly one of --spacing and --count"}},
                     "give exactly one of --spacing and --count");
  std::vector<std::string> notes;
  const geometry::ShapePtr shape = shape_from_argument(o.shape, notes);
  for (const auto& n : notes) spdlog::warn("{}", n);

  std::map<std::string, std::string> params;
  for (const auto& kv : o.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError({{"--param " + kv, "expected KEY=VALUE"}}, "expected KEY=VALUE");
    params[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  std::unique_ptr<Plugin> plugin;
  try {
    plugin = make_plugin(PluginKind::sampler, o.sampler, params, "--param");
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError({{"--sampler " + o.sampler, e.what()}}, e.what());
  }
  auto* sampler = dynamic_cast<geometry::Sampler*>(plugin.get());
  if (!sampler) throw Error("plugin '" + o.sampler + "' is registered as a sampler but is not one");

  auto backend = make_backend(o.backend, BackendOptions{o.threads, 0});
  geometry::SolidRequest request;
  request.name = o.shape;
  request.shape = shape;
  request.sampler = sampler;
  request.sampler_name = o.sampler;
  request.spacing = o.spacing;
  request.count = o.count;
  request.density = o.density;
  request.use_cache = o.use_cache;
  request.support_factor = o.support_factor;  // Eq. 4's support follows the spacing made
  geometry::SampledSolid solid;
  try {
    solid = geometry::sample_solid(request, *backend, geometry::Cache());
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError({{"solvo sample", e.what()}}, e.what());
  }
  spdlog::info("sdf grid {}x{}x{} in {:.3f} s{}; {} samples by '{}' in {:.3f} s{} on {}",
               solid.sdf.nodes(0), solid.sdf.nodes(1), solid.sdf.nodes(2), solid.sdf_seconds,
               solid.sdf_from_cache ? " (cached)" : "", solid.count, o.sampler,
               solid.sampling_seconds, solid.samples_from_cache ? " (cached)" : "",
               backend->description());

  const auto t0 = std::chrono::steady_clock::now();
  const geometry::SamplingMetrics m =
      geometry::measure_sampling(solid.positions, solid.sdf, solid.volume, o.support_factor);
  const double metrics_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double total_mass = 0;
  for (Real v : solid.mass.volume_mass) total_mass += double(v);

  // Files: FILE.h5/.xdmf and FILE.pvd/_000000.vtp through the writers, FILE.json.
  fs::path out(o.out);
  for (const char* e : {".h5", ".json", ".pvd", ".xdmf", ".vtp"})
    if (out.extension() == e) out.replace_extension();
  if (out.filename().empty()) throw InputError({{"--out", "names no file"}}, "--out names no file");
  const fs::path folder = out.has_parent_path() ? out.parent_path() : fs::path(".");
  fs::create_directories(folder);
  {
    Simulation sim(*backend, TimeSettings{0.0, 1e-3, 1e-9, 0.0, 0});
    sim.set_run_info({folder.string(), "", "solvo sample " + o.shape});
    sim.add_plugin("samples", std::make_unique<Samples>(solid));
    const std::map<std::string, std::string> file{{"file", out.filename().string()}};
    sim.add_plugin("hdf5", make_plugin(PluginKind::writer, "hdf5", file, "--out"));
    sim.add_plugin("vtk", make_plugin(PluginKind::writer, "vtk", file, "--out"));
    sim.initialise();
    sim.finish();
  }
  nlohmann::json j;
  j["shape"] = {{"argument", o.shape}, {"key", shape->key()}, {"volume", solid.volume}};
  j["sampler"] = {{"name", o.sampler}, {"key", sampler->key()}};
  j["backend"] = backend->description();
  j["timing"] = {{"sdf_seconds", solid.sdf_seconds},
                 {"sdf_from_cache", solid.sdf_from_cache},
                 {"sampling_seconds", solid.sampling_seconds},
                 {"samples_from_cache", solid.samples_from_cache},
                 {"volume_mass_seconds", solid.volume_mass_seconds},
                 {"metrics_seconds", metrics_seconds}};
  j["sdf_grid"] = {{"nodes", {solid.sdf.nodes(0), solid.sdf.nodes(1), solid.sdf.nodes(2)}},
                   {"cell", solid.sdf.cell()}};
  j["metrics"] = {{"count", m.count},
                  {"spacing", m.spacing},
                  {"fcc_distance", m.fcc_distance},
                  {"rho_min", m.rho_min},
                  {"rho_avg", m.rho_avg},
                  {"closest_pair_depth", m.closest_pair_depth},
                  {"interior_count", m.interior_count},
                  {"density_std", m.density_std},
                  {"outermost_distance", m.outermost_distance},
                  {"surface_layer_distance", m.surface_layer_distance},
                  {"shape_volume", m.shape_volume},
                  {"sampled_volume", m.sampled_volume},
                  {"q6", m.q6},
                  {"rdf_dr", m.rdf_dr},
                  {"rdf", m.rdf}};
  j["volume_mass"] = {{"density", o.density},
                      {"particle_mass", solid.mass.particle_mass},
                      {"total", total_mass},
                      {"density_times_volume", o.density * solid.volume},
                      {"interior_particles", solid.mass.interior}};
  j["notes"] = notes;
  const fs::path json = fs::path(out.string() + ".json");
  write_file_atomically(json.string(), j.dump(2) + "\n");

  std::cout << "samples          " << m.count << " (spacing " << m.spacing << " m)\n"
            << "rho_min, rho_avg " << m.rho_min << ", " << m.rho_avg
            << "  (nearest-neighbour distance / FCC distance " << m.fcc_distance
            << " m; the closest pair at depth " << -m.closest_pair_depth << " m)\n"
            << "density std      " << 100 * m.density_std << " % over " << m.interior_count
            << " interior samples\n"
            << "q6 (averaged)    " << m.q6 << "  (FCC 0.575, random about 0.1-0.2)\n"
            << "outermost        " << m.outermost_distance << " m from the surface; surface layer "
            << m.surface_layer_distance << " m\n"
            << "volume           shape " << m.shape_volume << " m^3, sampled " << m.sampled_volume
            << " m^3 (" << 100 * (m.sampled_volume / m.shape_volume - 1) << " %)\n"
            << "volume mass      total " << total_mass << " kg vs rho V "
            << o.density * solid.volume << " kg\n"
            << "wrote " << out.string() << ".{h5,xdmf,pvd,json} and " << out.string()
            << "_000000.vtp\n";
  return exit_ok;
}

}  // namespace solvo::app
