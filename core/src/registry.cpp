#include "solvo/registry.hpp"

#include <dlfcn.h>

#include <filesystem>

namespace solvo {

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::fluid:
      return "fluid";
    case PluginKind::boundary:
      return "boundary";
    case PluginKind::phenomenon:
      return "phenomenon";
    case PluginKind::rigid:
      return "rigid";
    case PluginKind::sampler:
      return "sampler";
    case PluginKind::writer:
      return "writer";
  }
  return "?";
}

const std::vector<PluginKind>& plugin_kinds() {
  static const std::vector<PluginKind> kinds{PluginKind::fluid,      PluginKind::boundary,
                                             PluginKind::phenomenon, PluginKind::rigid,
                                             PluginKind::sampler,    PluginKind::writer};
  return kinds;
}

Registry& Registry::instance() {
  static Registry registry;
  return registry;
}

void Registry::add(PluginInfo info) {
  if (auto it = plugins_.find(info.name); it != plugins_.end()) {
    if (it->second.type_name == info.type_name) return;
    const std::string msg = ("plugin registry: the name '" + info.name + "' is taken by a " +
                             to_string(it->second.kind) + " plugin from " + it->second.origin +
                             "; cannot register another from " + origin_);
    // Inside dlopen() an exception would cross C code: report it once loading is done.
    if (loading_) {
      load_error_ = msg;
      return;
    }
    throw Error(msg);
  }
  info.origin = origin_;
  const std::string name = info.name;
  plugins_.emplace(name, std::move(info));
}

const PluginInfo* Registry::find(const std::string& name) const {
  auto it = plugins_.find(name);
  return it == plugins_.end() ? nullptr : &it->second;
}

const PluginInfo& Registry::get(PluginKind kind, const std::string& name) const {
  const PluginInfo* info = find(name);
  if (info && info->kind == kind) return *info;
  std::vector<std::string> names;
  for (const auto* p : list(kind)) names.push_back(p->name);
  std::string msg = "unknown " + std::string(to_string(kind)) + " plugin '" + name + "'";
  if (info) msg += " ('" + name + "' is a " + to_string(info->kind) + " plugin)";
  if (auto n = nearest(name, names); !n.empty()) msg += " (did you mean '" + n + "'?)";
  msg += "; registered " + std::string(to_string(kind)) + " plugins: ";
  if (names.empty()) msg += "none";
  for (std::size_t i = 0; i < names.size(); ++i) msg += (i ? ", " : "") + names[i];
  throw Error(msg);
}

std::vector<const PluginInfo*> Registry::list(PluginKind kind) const {
  std::vector<const PluginInfo*> out;
  for (const auto& [name, info] : plugins_)
    if (info.kind == kind) out.push_back(&info);
  return out;
}

std::vector<const PluginInfo*> Registry::list() const {
  std::vector<const PluginInfo*> out;
  for (PluginKind k : plugin_kinds())
    for (const auto* p : list(k)) out.push_back(p);
  return out;
}

void load_plugin_library(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error("plugin library '" + path + "': no such file");
  Registry& registry = Registry::instance();
  registry.origin_ = path;
  registry.loading_ = true;
  registry.load_error_.clear();
  void* handle = dlopen(std::filesystem::absolute(path).c_str(), RTLD_NOW | RTLD_LOCAL);
  registry.origin_ = "built-in";
  registry.loading_ = false;
  if (!handle) throw Error("plugin library '" + path + "': " + dlerror());
  if (!registry.load_error_.empty()) throw Error(registry.load_error_);
  // The handle stays open for the process lifetime: the plugins' code lives in it.
}

}  // namespace solvo
