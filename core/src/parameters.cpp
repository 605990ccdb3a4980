#include "solvo/parameters.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>

namespace solvo {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::boolean:
      return "bool";
    case ParamType::integer:
      return "integer";
    case ParamType::real:
      return "real";
    case ParamType::vec3:
      return "vec3";
    case ParamType::string:
      return "string";
    case ParamType::choice:
      return "choice";
    case ParamType::path:
      return "path";
    case ParamType::shape:
      return "shape";
    case ParamType::interval:
      return "interval";
    case ParamType::blocks:
      return "list of blocks";
    case ParamType::vec2:
      return "vec2";
  }
  return "?";
}

namespace {

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string vec3_text(const std::array<double, 3>& v) {
  return "[" + number_text(v[0]) + ", " + number_text(v[1]) + ", " + number_text(v[2]) + "]";
}

std::optional<double> parse_real(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// NaN or infinity however it is spelt: strtod's (nan, inf, infinity, any case, a sign),
/// YAML's (.nan, .inf, .Inf, .NaN, .INF) and a number past the range of a double (1e400).
bool non_finite_text(const std::string& text) {
  std::string t;
  for (char c : text) t += char(std::tolower(static_cast<unsigned char>(c)));
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  if (!t.empty() && t[0] == '.') t.erase(0, 1);
  if (t == "nan" || t == "inf" || t == "infinity" || t.rfind("nan(", 0) == 0) return true;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  return end != begin && *end == '\0' && (!std::isfinite(v) || (errno == ERANGE && v != 0));
}

std::optional<long long> parse_integer(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(begin, &end, 10);
  if (end == begin || *end != '\0' || errno == ERANGE) return std::nullopt;
  return v;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

}  // namespace

std::string ParamSpec::range_text() const {
  if (!min && !max) return "";
  return std::string(min && !min_exclusive ? "[" : "(") + (min ? number_text(*min) : "-inf") +
         ", " + (max ? number_text(*max) : "inf") + (max ? "]" : ")");
}

namespace {
ParamSpec spec(const std::string& key, ParamType type, const std::string& unit,
               const std::string& doc) {
  ParamSpec s;
  s.key = key;
  s.type = type;
  s.unit = unit;
  s.doc = doc;
  return s;
}
}  // namespace

ParamSpec& Schema::add(ParamSpec spec) {
  if (find(spec.key)) throw Error("parameter schema: key '" + spec.key + "' declared twice");
  specs_.push_back(std::move(spec));
  return specs_.back();
}

const ParamSpec* Schema::find(const std::string& key) const {
  for (const auto& s : specs_)
    if (s.key == key) return &s;
  return nullptr;
}

ParamSpec& Schema::boolean(const std::string& key, std::optional<bool> def,
                           const std::string& doc) {
  ParamSpec s = spec(key, ParamType::boolean, "", doc);
  if (def) s.default_text = *def ? "true" : "false";
  return add(std::move(s));
}
ParamSpec& Schema::integer(const std::string& key, std::optional<long long> def,
                           const std::string& doc) {
  ParamSpec s = spec(key, ParamType::integer, "1", doc);
  if (def) s.default_text = std::to_string(*def);
  return add(std::move(s));
}
ParamSpec& Schema::real(const std::string& key, std::optional<double> def, const std::string& unit,
                        const std::string& doc) {
  ParamSpec s = spec(key, ParamType::real, unit, doc);
  if (def) s.default_text = number_text(*def);
  return add(std::move(s));
}
ParamSpec& Schema::vec3(const std::string& key, std::optional<std::array<double, 3>> def,
                        const std::string& unit, const std::string& doc) {
  ParamSpec s = spec(key, ParamType::vec3, unit, doc);
  if (def) s.default_text = vec3_text(*def);
  return add(std::move(s));
}
ParamSpec& Schema::string(const std::string& key, std::optional<std::string> def,
                          const std::string& doc) {
  ParamSpec s = spec(key, ParamType::string, "", doc);
  s.default_text = def;
  return add(std::move(s));
}
ParamSpec& Schema::choice(const std::string& key, std::vector<std::string> choices,
                          std::optional<std::string> def, const std::string& doc) {
  ParamSpec s = spec(key, ParamType::choice, "", doc);
  s.default_text = def;
  s.choices = std::move(choices);
  return add(std::move(s));
}
ParamSpec& Schema::path(const std::string& key, std::optional<std::string> def,
                        const std::string& doc) {
  ParamSpec s = spec(key, ParamType::path, "", doc);
  s.default_text = def;
  return add(std::move(s));
}

ParamSpec& Schema::shape(const std::string& key, bool required, const std::string& doc) {
  ParamSpec s = spec(key, ParamType::shape, "", doc);
  if (!required) s.default_text = "";  // absent: no shape
  return add(std::move(s));
}

ParamSpec& Schema::vec2(const std::string& key, std::optional<std::array<double, 2>> def,
                        const std::string& unit, const std::string& doc) {
  ParamSpec s = spec(key, ParamType::vec2, unit, doc);
  if (def) s.default_text = "[" + number_text((*def)[0]) + ", " + number_text((*def)[1]) + "]";
  return add(std::move(s));
}

ParamSpec& Schema::interval(const std::string& key, const std::string& unit,
                            const std::string& doc) {
  ParamSpec s = spec(key, ParamType::interval, unit, doc);
  s.default_text = "";  // absent: no interval
  return add(std::move(s));
}

ParamSpec& Schema::blocks(const std::string& key, Schema items, const std::string& doc) {
  ParamSpec s = spec(key, ParamType::blocks, "", doc);
  s.default_text = "";  // absent: no blocks
  s.items = std::make_shared<const Schema>(std::move(items));
  return add(std::move(s));
}

MapSource::MapSource(std::map<std::string, std::string> values, std::string location)
    : location_(std::move(location)) {
  for (auto& [key, text] : values) {
    SourceValue v;
    v.location = location_.empty() ? key : location_ + ": " + key;
    const std::string t = trim(text);
    if (t.size() >= 2 && t.front() == '[' && t.back() == ']') {
      v.is_list = true;
      std::stringstream items(t.substr(1, t.size() - 2));
      std::string item;
      while (std::getline(items, item, ',')) v.items.push_back(trim(item));
    } else {
      v.items.push_back(t);
    }
    values_[key] = std::move(v);
  }
}

std::vector<std::string> MapSource::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : values_) out.push_back(k);
  return out;
}

const SourceValue* MapSource::find(const std::string& key) const {
  auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

void Diagnostics::error(std::string location, std::string message) {
  items_.push_back({std::move(location), std::move(message)});
}

std::string Diagnostics::str() const {
  std::string out;
  for (const auto& d : items_) {
    if (!out.empty()) out += '\n';
    out += d.location.empty() ? d.message : d.location + ": " + d.message;
  }
  return out;
}

namespace {
/// (file, line, column) of "file:line:col"; other locations sort by their text, line 0.
std::tuple<std::string, long, long> position(const std::string& location) {
  const auto c2 = location.rfind(':');
  const auto c1 =
      c2 == std::string::npos || c2 == 0 ? std::string::npos : location.rfind(':', c2 - 1);
  if (c1 != std::string::npos) {
    char* e1 = nullptr;
    char* e2 = nullptr;
    const std::string l = location.substr(c1 + 1, c2 - c1 - 1), c = location.substr(c2 + 1);
    const long line = std::strtol(l.c_str(), &e1, 10), col = std::strtol(c.c_str(), &e2, 10);
    if (!l.empty() && !c.empty() && *e1 == '\0' && *e2 == '\0')
      return {location.substr(0, c1), line, col};
  }
  return {location, 0, 0};
}
}  // namespace

void Diagnostics::throw_if_any() const {
  if (items_.empty()) return;
  // Report in file order, whatever order the checks found them in.
  Diagnostics sorted = *this;
  std::stable_sort(sorted.items_.begin(), sorted.items_.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return position(a.location) < position(b.location);
                   });
  throw InputError(sorted.items_, sorted.str());
}

std::string nearest(const std::string& key, const std::vector<std::string>& candidates) {
  // Levenshtein distance; a typo is at most a third of the key's length away.
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best_d <= std::max<std::size_t>(2, key.size() / 3) ? best : "";
}

namespace {

/// Parses one value of `spec`; returns an error message or the value.
std::variant<std::string, Parameters::Value> parse(const ParamSpec& spec, const SourceValue& v) {
  using Result = std::variant<std::string, Parameters::Value>;
  const auto expect_scalar = [&]() -> const std::string* {
    return v.is_list || v.items.size() != 1 ? nullptr : &v.items[0];
  };
  const auto in_range = [&](double x) -> std::string {
    const bool low = spec.min && (spec.min_exclusive ? !(x > *spec.min) : !(x >= *spec.min));
    const bool high = spec.max && !(x <= *spec.max);
    if (low || high)
      return "value " + number_text(x) + " of '" + spec.key + "' is out of range " +
             spec.range_text();
    return "";
  };
  const auto not_finite = [&](const std::string& text) {
    return "'" + spec.key + "' must be a finite real, got '" + text + "' (NaN or infinity)";
  };
  const std::string type_error =
      "'" + spec.key + "' expects " +
      (spec.type == ParamType::vec3       ? std::string("a list of 3 reals")
       : spec.type == ParamType::interval ? std::string("a list [lo, hi] of 2 reals")
       : spec.type == ParamType::vec2     ? std::string("a list of 2 reals")
       : spec.type == ParamType::integer  ? std::string("an integer")
                                          : std::string("a ") + to_string(spec.type));
  switch (spec.type) {
    case ParamType::boolean: {
      const std::string* s = expect_scalar();
      if (s && *s == "true") return Result(Parameters::Value(true));
      if (s && *s == "false") return Result(Parameters::Value(false));
      return type_error + " (true or false)" + (s ? ", got '" + *s + "'" : "");
    }
    case ParamType::integer: {
      const std::string* s = expect_scalar();
      const auto x = s ? parse_integer(*s) : std::nullopt;
      if (!x) return type_error + (s ? ", got '" + *s + "'" : ", got a list");
      if (auto e = in_range(double(*x)); !e.empty()) return e;
      return Result(Parameters::Value(*x));
    }
    case ParamType::real: {
      const std::string* s = expect_scalar();
      const auto x = s ? parse_real(*s) : std::nullopt;
      if (!x && s && non_finite_text(*s)) return not_finite(*s);
      if (!x) return type_error + (s ? ", got '" + *s + "'" : ", got a list");
      if (auto e = in_range(*x); !e.empty()) return e;
      return Result(Parameters::Value(*x));
    }
    case ParamType::vec3: {
      if (!v.is_list || v.items.size() != 3) return type_error;
      std::array<double, 3> out{};
      for (int k = 0; k < 3; ++k) {
        const auto x = parse_real(v.items[k]);
        if (!x && non_finite_text(v.items[k]))
          return not_finite(v.items[k]) + " at position " + std::to_string(k);
        if (!x) return type_error + ", got '" + v.items[k] + "' at position " + std::to_string(k);
        out[k] = *x;
      }
      return Result(Parameters::Value(out));
    }
    case ParamType::string:
    case ParamType::path: {
      const std::string* s = expect_scalar();
      if (!s) return type_error + ", got a list";
      const bool optional = spec.default_text && spec.default_text->empty();
      if (spec.type == ParamType::path && s->empty() && !optional)
        return "'" + spec.key + "' is an empty path";
      return Result(Parameters::Value(*s));
    }
    case ParamType::choice: {
      const std::string* s = expect_scalar();
      if (s && std::find(spec.choices.begin(), spec.choices.end(), *s) != spec.choices.end())
        return Result(Parameters::Value(*s));
      std::string msg = "'" + spec.key + "' must be one of: " + join(spec.choices);
      if (s) {
        msg += "; got '" + *s + "'";
        if (auto n = nearest(*s, spec.choices); !n.empty()) msg += " (did you mean '" + n + "'?)";
      }
      return msg;
    }
    case ParamType::vec2:
    case ParamType::interval: {
      if (!v.is_list || v.items.size() != 2) return type_error;
      std::array<double, 2> out{};
      for (int k = 0; k < 2; ++k) {
        const auto x = parse_real(v.items[k]);
        if (!x && non_finite_text(v.items[k]))
          return not_finite(v.items[k]) + " at position " + std::to_string(k);
        if (!x) return type_error + ", got '" + v.items[k] + "' at position " + std::to_string(k);
        if (auto e = in_range(*x); !e.empty()) return e;
        out[k] = *x;
      }
      if (spec.type == ParamType::vec2) return Result(Parameters::Value(std::any(out)));
      if (!(out[0] < out[1]))
        return "'" + spec.key + "' is an interval [lo, hi] with lo < hi, got [" +
               number_text(out[0]) + ", " + number_text(out[1]) + "]";
      return Result(Parameters::Value(std::any(out)));
    }
    case ParamType::shape:  // read by bind(), which holds the diagnostics
    case ParamType::blocks:
      break;
  }
  return std::string("unsupported parameter type");
}

}  // namespace

Parameters Parameters::bind(const std::string& owner, const Schema& schema,
                            const ParameterSource& source, Diagnostics& errors) {
  Parameters p;
  p.owner_ = owner;
  p.where_ = source.location();
  const std::size_t errors_before = errors.items().size();
  const std::string prefix = owner.empty() ? "" : owner + ": ";
  std::vector<std::string> declared;
  for (const auto& spec : schema.specs()) declared.push_back(spec.key);

  for (const auto& key : source.keys()) {
    if (schema.find(key)) continue;
    std::string msg = prefix + "unknown key '" + key + "'";
    if (auto n = nearest(key, declared); !n.empty()) msg += " (did you mean '" + n + "'?)";
    if (!declared.empty()) msg += "; valid keys: " + join(declared);
    errors.error(source.find(key)->location, msg);
  }
  for (const auto& spec : schema.specs()) {
    const SourceValue* given = source.find(spec.key);
    SourceValue fallback;
    if (!given) {
      if (!spec.default_text) {
        errors.error(source.location(),
                     prefix + "missing required key '" + spec.key + "' (" + spec.doc + ")");
        continue;
      }
      const MapSource defaults(std::map<std::string, std::string>{{spec.key, *spec.default_text}});
      fallback = *defaults.find(spec.key);
      fallback.location = "default";
      given = &fallback;
    }
    if (spec.type == ParamType::shape) {
      if (given == &fallback) {  // optional and absent
        p.values_[spec.key] = std::any();
      } else if (!given->read_block) {
        errors.error(given->location, prefix + "'" + spec.key +
                                          "' expects a shape block, e.g. {type: box, size: "
                                          "[0.1, 0.1, 0.1]} (see the shapes in docs/scenes.md)");
        continue;
      } else {
        const std::size_t before = errors.items().size();
        std::any shape = given->read_block(ParamType::shape, errors);
        if (errors.items().size() != before) continue;
        p.values_[spec.key] = std::move(shape);
      }
      p.locations_[spec.key] = given->location;
      continue;
    }
    if (spec.type == ParamType::blocks) {
      if (given == &fallback) {  // absent: no blocks
        p.values_[spec.key] = std::any(std::vector<Parameters>());
      } else if (!given->read_blocks || !given->is_list) {
        errors.error(given->location, prefix + "'" + spec.key +
                                          "' expects a list of blocks, each a mapping {key: "
                                          "value, ...}");
        continue;
      } else {
        const std::size_t before = errors.items().size();
        std::any items = given->read_blocks(*spec.items, spec.key, errors);
        if (errors.items().size() != before) continue;
        p.values_[spec.key] = std::move(items);
      }
      p.locations_[spec.key] = given->location;
      continue;
    }
    if (spec.type == ParamType::interval && given == &fallback) {  // optional and absent
      p.values_[spec.key] = std::any();
      p.locations_[spec.key] = given->location;
      continue;
    }
    auto parsed = parse(spec, *given);
    if (auto* message = std::get_if<std::string>(&parsed)) {
      errors.error(given->location, prefix + *message);
      continue;
    }
    p.values_[spec.key] = std::get<Value>(parsed);
    p.locations_[spec.key] = given->location;
  }
  if (errors.items().size() == errors_before)
    for (const auto& check : schema.checks()) check(p, errors);
  return p;
}

template <class T>
const T& Parameters::get(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end())
    throw Error(owner_ + ": parameter '" + key + "' was not declared or failed to parse");
  if (const T* v = std::get_if<T>(&it->second)) return *v;
  throw Error(owner_ + ": parameter '" + key + "' read with the wrong type");
}

Vec3 Parameters::vec3(const std::string& key) const {
  const auto& v = get<std::array<double, 3>>(key);
  return {Real(v[0]), Real(v[1]), Real(v[2])};
}

std::optional<std::array<double, 2>> Parameters::interval(const std::string& key) const {
  const std::any& value = get<std::any>(key);
  if (!value.has_value()) return std::nullopt;
  return std::any_cast<std::array<double, 2>>(value);
}

std::array<double, 2> Parameters::vec2(const std::string& key) const {
  return std::any_cast<std::array<double, 2>>(get<std::any>(key));
}

const std::vector<Parameters>& Parameters::blocks(const std::string& key) const {
  const std::any& value = get<std::any>(key);
  const auto* items = std::any_cast<std::vector<Parameters>>(&value);
  if (!items) throw Error(owner_ + ": parameter '" + key + "' is not a list of blocks");
  return *items;
}

const std::string& Parameters::location(const std::string& key) const {
  auto it = locations_.find(key);
  if (it == locations_.end()) throw Error(owner_ + ": parameter '" + key + "' was not declared");
  return it->second;
}

void Parameters::resolve_paths(const Schema& schema, const std::string& base_dir,
                               Diagnostics& errors) {
  for (const auto& spec : schema.specs()) {
    if (spec.type != ParamType::path) continue;
    auto it = values_.find(spec.key);
    if (it == values_.end()) continue;
    auto& text = std::get<std::string>(it->second);
    if (text.empty()) continue;  // an optional path left out
    std::filesystem::path p(text);
    if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
    text = p.lexically_normal().string();
    if (!spec.must_exist) continue;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) {
      errors.error(locations_[spec.key],
                   owner_ + ": '" + spec.key + "': no such file '" + text + "'");
    } else if (!std::ifstream(p).good()) {
      errors.error(locations_[spec.key],
                   owner_ + ": '" + spec.key + "': cannot read '" + text + "'");
    }
  }
}

template const bool& Parameters::get<bool>(const std::string&) const;
template const long long& Parameters::get<long long>(const std::string&) const;
template const double& Parameters::get<double>(const std::string&) const;
template const std::string& Parameters::get<std::string>(const std::string&) const;
template const std::any& Parameters::get<std::any>(const std::string&) const;

}  // namespace solvo
