#include "scene_diff.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>

namespace solvo::app {

namespace {

void flatten(const YAML::Node& node, const std::string& key,
             std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      flatten(it->second, key.empty() ? it->first.Scalar() : key + "." + it->first.Scalar(), out);
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      flatten(node[i], key.empty() ? std::to_string(i) : key + "." + std::to_string(i), out);
    if (node.size() == 0) out[key] = "[]";
  } else {
    out[key] = node.IsNull() ? "~" : node.Scalar();
  }
}

std::map<std::string, std::string> flat(const std::string& yaml) {
  std::map<std::string, std::string> out;
  flatten(YAML::Load(yaml), "", out);
  return out;
}

}  // namespace

std::vector<std::string> differing_keys(const std::string& yaml_a, const std::string& yaml_b,
                                        const std::vector<std::string>& ignored) {
  const auto a = flat(yaml_a), b = flat(yaml_b);
  std::vector<std::string> keys;
  auto skip = [&](const std::string& k) {
    return std::find(ignored.begin(), ignored.end(), k) != ignored.end();
  };
  for (const auto& [k, v] : a) {
    auto it = b.find(k);
    if ((it == b.end() || it->second != v) && !skip(k)) keys.push_back(k);
  }
  for (const auto& [k, v] : b)
    if (!a.count(k) && !skip(k)) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace solvo::app
