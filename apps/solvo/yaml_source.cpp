#include "yaml_source.hpp"

namespace solvo::app {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

YamlSource::YamlSource(const YAML::Node& block, const std::string& file, const std::string& path,
                       const std::map<std::string, std::string>& overridden,
                       std::set<std::string> skip)
    : location_(where(file, block)) {
  for (auto it = block.begin(); it != block.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (skip.count(key)) continue;
    const YAML::Node value = it->second;  // a copy: the iterator yields a temporary pair
    SourceValue v;
    const std::string full = path.empty() ? key : path + "." + key;
    auto o = overridden.find(full);
    v.location = o != overridden.end() ? o->second : where(file, it->first);
    if (value.IsSequence()) {
      v.is_list = true;
      for (const auto& item : value)
        v.items.push_back(item.IsScalar()
                              ? item.Scalar()
                              : "<" + std::string(item.IsMap() ? "mapping" : "list") + ">");
    } else if (value.IsScalar()) {
      v.items.push_back(value.Scalar());
    } else if (value.IsNull()) {
      v.items.push_back("");
    }  // a mapping: no items, so every type check fails with a clear message
    keys_.push_back(key);
    values_[key] = std::move(v);
  }
}

const SourceValue* YamlSource::find(const std::string& key) const {
  auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

}  // namespace solvo::app
