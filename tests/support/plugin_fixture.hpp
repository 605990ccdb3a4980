#pragma once
// Creating a built-in plugin from key/value text, as a scene block would, for tests.
#include <map>
#include <memory>
#include <string>

#include "solvo/builtin_plugins.hpp"
#include "solvo/registry.hpp"

namespace solvo::test {

/// Binds `keys` against the plugin's declaration (throwing InputError on any problem) and
/// creates it.
inline std::unique_ptr<Plugin> create_plugin(PluginKind kind, const std::string& name,
                                             const std::map<std::string, std::string>& keys) {
  register_builtin_plugins();
  const PluginInfo& info = Registry::instance().get(kind, name);
  Diagnostics errors;
  const Parameters p = Parameters::bind(name, info.schema, MapSource(keys), errors);
  errors.throw_if_any();
  return info.create(p);
}

}  // namespace solvo::test
