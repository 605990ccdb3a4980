#pragma once
// What the benchmark programs share: the machine and the time their JSON is stamped with,
// and a plugin made from key/value text as a scene block would give it.
#include <sys/utsname.h>

#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "solvo/registry.hpp"

namespace solvo::bench {

/// "host, CPU model, N hardware threads".
inline std::string machine() {
  utsname u{};
  uname(&u);
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  return std::string(u.nodename) + ", " + cpu + ", " +
         std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

/// Now, in UTC, by strftime's `format` ("%Y-%m-%d", "%Y-%m-%dT%H:%M:%SZ").
inline std::string utc(const char* format) {
  const std::time_t t = std::time(nullptr);
  char s[32];
  std::strftime(s, sizeof s, format, std::gmtime(&t));
  return s;
}

/// A plugin of `kind` from key/value text, checked against its declaration.
inline std::unique_ptr<Plugin> make_plugin(PluginKind kind, const std::string& name,
                                           const std::map<std::string, std::string>& keys) {
  const PluginInfo& info = Registry::instance().get(kind, name);
  Diagnostics errors;
  const Parameters p = Parameters::bind(name, info.schema, MapSource(keys), errors);
  errors.throw_if_any();
  return info.create(p);
}

}  // namespace solvo::bench
