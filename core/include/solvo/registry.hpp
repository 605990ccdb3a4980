#pragma once
// The registry of plugins by name. Built-in plugins are registered by the generated
// register_builtin_plugins(); out-of-tree plugins by load_plugin_library(), which
// dlopen()s a shared library whose SOLVO_REGISTER_PLUGIN lines run as it loads.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "solvo/plugin.hpp"

namespace solvo {

struct PluginInfo {
  PluginKind kind = PluginKind::phenomenon;
  std::string name;
  std::string doc;
  Schema schema;
  /// Keys the plugin reads from each entry of the scene's `solids:` (its material data, such
  /// as dissolution's activation_energy), declared by an optional static declare_solid();
  /// empty for most plugins.
  Schema solid_schema;
  std::function<std::unique_ptr<Plugin>(const Parameters&)> create;
  std::string type_name;  ///< typeid name, so registering the same plugin twice is harmless
  std::string origin;     ///< "built-in" or the library it was loaded from
};

class Registry {
 public:
  static Registry& instance();

  /// Adds a plugin. The same type under the same name again is a no-op; another type under
  /// a taken name is an error naming both origins.
  void add(PluginInfo info);
  /// The plugin `name` of `kind`; an error lists the registered ones of that kind and
  /// suggests the nearest name.
  const PluginInfo& get(PluginKind kind, const std::string& name) const;
  /// The plugin `name` of any kind, or nullptr.
  const PluginInfo* find(const std::string& name) const;
  std::vector<const PluginInfo*> list(PluginKind kind) const;
  std::vector<const PluginInfo*> list() const;

 private:
  friend void load_plugin_library(const std::string& path);
  std::map<std::string, PluginInfo> plugins_;
  std::string origin_ = "built-in";
  bool loading_ = false;
  std::string load_error_;
};

namespace detail {
template <class T, class = void>
struct declares_solid_keys : std::false_type {};
template <class T>
struct declares_solid_keys<T, std::void_t<decltype(T::declare_solid(std::declval<Schema&>()))>>
    : std::true_type {};
}  // namespace detail

template <class T>
PluginInfo make_plugin_info(PluginKind kind, const char* name) {
  PluginInfo info;
  info.kind = kind;
  info.name = name;
  info.doc = T::doc;
  T::declare(info.schema);
  if constexpr (detail::declares_solid_keys<T>::value) T::declare_solid(info.solid_schema);
  info.create = [](const Parameters& p) -> std::unique_ptr<Plugin> {
    return std::make_unique<T>(p);
  };
  info.type_name = typeid(T).name();
  return info;
}

/// Loads an out-of-tree plugin library; an error names the file and the loader's reason.
void load_plugin_library(const std::string& path);

}  // namespace solvo

/// Registers plugin TYPE as NAME (an identifier) of kind KIND (fluid, boundary,
/// phenomenon, rigid, sampler or writer). Use once per plugin, at file scope.
#define SOLVO_REGISTER_PLUGIN(KIND, NAME, TYPE)                             \
  void solvo_register_plugin_##NAME() {                                     \
    ::solvo::Registry::instance().add(                                      \
        ::solvo::make_plugin_info<TYPE>(::solvo::PluginKind::KIND, #NAME)); \
  }                                                                         \
  [[maybe_unused]] static const bool solvo_registered_##NAME =              \
      (solvo_register_plugin_##NAME(), true);
