#pragma once
// Parameters are declared, not parsed ad hoc. A plugin declares each key it reads in a
// Schema (type, default, unit, range, one-line doc); bind() checks a ParameterSource
// against it and reports every problem at once: unknown keys (with the nearest valid key),
// wrong types, values out of range, missing required keys. The source abstracts where
// values come from (a YAML scene, --set on the command line, a test), so this knows no
// file format.
#include <any>
#include <array>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "solvo/error.hpp"
#include "solvo/vec3.hpp"

namespace solvo {

/// `shape`: a block that the scene's reader turns into a geometry shape (any shape or CSG a
/// solid takes); the core carries it without knowing what it is (geometry::shape_parameter
/// reads it). `interval`: a list [lo, hi] of two reals with lo < hi. `blocks`: a list of
/// mappings, each checked against its own schema (ParamSpec::items), e.g. a solid's layers.
/// `vec2`: a list of two reals (range() bounds both).
enum class ParamType {
  boolean,
  integer,
  real,
  vec3,
  string,
  choice,
  path,
  shape,
  interval,
  blocks,
  vec2
};
const char* to_string(ParamType type);

class Schema;
class Parameters;
class Diagnostics;

struct ParamSpec {
  std::string key;
  ParamType type = ParamType::real;
  std::string unit;  ///< SI unit; empty for non-numeric keys, "1" for dimensionless
  std::string doc;
  std::optional<std::string> default_text;  ///< none: the key is required
  std::optional<double> min, max;           ///< inclusive bounds for integer and real
  bool min_exclusive = false;
  std::vector<std::string> choices;     ///< for ParamType::choice
  std::shared_ptr<const Schema> items;  ///< for ParamType::blocks: the keys of each item

  /// Inclusive range [lo, hi].
  ParamSpec& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  ParamSpec& at_least(double lo) {
    min = lo;
    return *this;
  }
  /// For ParamType::path: the file must exist and be readable when the scene is loaded.
  ParamSpec& input_file() {
    must_exist = true;
    return *this;
  }
  bool must_exist = false;
  /// Strictly greater than zero.
  ParamSpec& positive() {
    min = 0;
    min_exclusive = true;
    return *this;
  }
  /// A textual description of the allowed range, e.g. "(0, inf)", "[0, 1]"; empty if none.
  std::string range_text() const;
};

class Schema {
 public:
  ParamSpec& boolean(const std::string& key, std::optional<bool> def, const std::string& doc);
  ParamSpec& integer(const std::string& key, std::optional<long long> def, const std::string& doc);
  ParamSpec& real(const std::string& key, std::optional<double> def, const std::string& unit,
                  const std::string& doc);
  ParamSpec& vec3(const std::string& key, std::optional<std::array<double, 3>> def,
                  const std::string& unit, const std::string& doc);
  ParamSpec& string(const std::string& key, std::optional<std::string> def, const std::string& doc);
  ParamSpec& choice(const std::string& key, std::vector<std::string> choices,
                    std::optional<std::string> def, const std::string& doc);
  /// A file path, made absolute against the scene's folder; default "": optional (the value
  /// is then empty).
  ParamSpec& path(const std::string& key, std::optional<std::string> def, const std::string& doc);
  ParamSpec& vec2(const std::string& key, std::optional<std::array<double, 2>> def,
                  const std::string& unit, const std::string& doc);
  /// A shape block; `required` false: the key may be left out (geometry::shape_parameter then
  /// gives nullptr).
  ParamSpec& shape(const std::string& key, bool required, const std::string& doc);
  /// An optional interval [lo, hi] (a list of two reals, lo < hi; range() bounds both ends);
  /// Parameters::interval gives nothing where it is left out.
  ParamSpec& interval(const std::string& key, const std::string& unit, const std::string& doc);
  /// An optional list of blocks (mappings), each bound against `items` with its own
  /// locations, unknown keys and checks; left out: an empty list (Parameters::blocks).
  ParamSpec& blocks(const std::string& key, Schema items, const std::string& doc);
  /// A check of the bound values as a whole (keys that exclude each other, ...), run by
  /// bind() once every key of a block has bound without error; it adds its errors.
  using Check = std::function<void(const Parameters&, Diagnostics&)>;
  void check(Check check) { checks_.push_back(std::move(check)); }
  const std::vector<Check>& checks() const { return checks_; }

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& key) const;

 private:
  ParamSpec& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
  std::vector<Check> checks_;
};

/// A raw value as the source holds it: one scalar text or a list of texts, with where it
/// came from ("scene.yaml:12:5", "--set fluid.density").
struct SourceValue {
  std::vector<std::string> items;
  bool is_list = false;
  std::string location;
  /// For a block (a mapping): reads it as a value of the given type (ParamType::shape), adding
  /// its errors; empty where the source has no reader for blocks or the value is a scalar.
  std::function<std::any(ParamType, Diagnostics&)> read_block;
  /// For a list of blocks (ParamType::blocks): binds each item against `items` (owner
  /// `owner`.INDEX), adding their errors; returns std::vector<Parameters>. Empty where the
  /// source has no reader for blocks.
  std::function<std::any(const Schema& items, const std::string& owner, Diagnostics&)> read_blocks;
};

class ParameterSource {
 public:
  virtual ~ParameterSource() = default;
  virtual std::vector<std::string> keys() const = 0;
  virtual const SourceValue* find(const std::string& key) const = 0;
  /// Where the block as a whole is, for errors about keys that are missing.
  virtual std::string location() const = 0;
};

/// Values from a map of key -> text; "[a, b, c]" is read as a list. For tests, built-in
/// scenes and command-line overrides.
class MapSource final : public ParameterSource {
 public:
  explicit MapSource(std::map<std::string, std::string> values, std::string location = "");
  MapSource(std::initializer_list<std::pair<const std::string, std::string>> values,
            std::string location = "")
      : MapSource(std::map<std::string, std::string>(values), std::move(location)) {}
  std::vector<std::string> keys() const override;
  const SourceValue* find(const std::string& key) const override;
  std::string location() const override { return location_; }

 private:
  std::map<std::string, SourceValue> values_;
  std::string location_;
};

struct Diagnostic {
  std::string location;
  std::string message;
};

/// Errors collected while reading input, reported together.
class Diagnostics {
 public:
  void error(std::string location, std::string message);
  bool empty() const { return items_.empty(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  /// One line per error: "location: message".
  std::string str() const;
  /// Throws InputError holding every error, if there is any.
  void throw_if_any() const;

 private:
  std::vector<Diagnostic> items_;
};

/// Invalid input: every problem found, one per line, each with its location.
class InputError : public Error {
 public:
  explicit InputError(std::vector<Diagnostic> items, const std::string& text)
      : Error(text), items_(std::move(items)) {}
  const std::vector<Diagnostic>& items() const { return items_; }

 private:
  std::vector<Diagnostic> items_;
};

/// Thrown by code that builds something from bound Parameters when the value of one key is
/// wrong in a way no schema can say (a file that cannot be read, keys that exclude each
/// other): the scene's readers report it at that key's location, with the key.
class ParameterError : public Error {
 public:
  ParameterError(std::string key, const std::string& message)
      : Error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// The checked values of one plugin's parameters.
class Parameters {
 public:
  /// std::any: a block read by the source (a shape), empty when an optional one is absent.
  using Value = std::variant<bool, long long, double, std::array<double, 3>, std::string, std::any>;

  /// Checks `source` against `schema`; adds every problem to `errors` prefixed by `owner`
  /// (e.g. "plugin 'gravity_box'"). Keys in the source that the schema does not declare
  /// are errors, with the nearest declared key suggested.
  static Parameters bind(const std::string& owner, const Schema& schema,
                         const ParameterSource& source, Diagnostics& errors);

  bool boolean(const std::string& key) const { return get<bool>(key); }
  long long integer(const std::string& key) const { return get<long long>(key); }
  double real(const std::string& key) const { return get<double>(key); }
  Vec3 vec3(const std::string& key) const;
  const std::string& string(const std::string& key) const { return get<std::string>(key); }
  /// A block value (ParamType::shape): what the source's reader made of it; empty if absent.
  const std::any& object(const std::string& key) const { return get<std::any>(key); }
  /// A pair of reals (ParamType::vec2).
  std::array<double, 2> vec2(const std::string& key) const;
  /// An interval (ParamType::interval), or nothing where it was left out.
  std::optional<std::array<double, 2>> interval(const std::string& key) const;
  /// A list of blocks (ParamType::blocks), each bound against the item schema.
  const std::vector<Parameters>& blocks(const std::string& key) const;
  /// Whether the source gave `key` (false where the schema's default was used).
  bool given(const std::string& key) const { return location(key) != "default"; }
  /// Where the block itself is (the source's location), for errors about the whole block.
  const std::string& where() const { return where_; }
  /// Where the value came from ("default" when the schema's default was used).
  const std::string& location(const std::string& key) const;
  const std::string& owner() const { return owner_; }
  /// Makes every relative path-typed value absolute against `base_dir` (the scene file's
  /// folder) and reports input files that are missing or unreadable.
  void resolve_paths(const Schema& schema, const std::string& base_dir, Diagnostics& errors);

 private:
  template <class T>
  const T& get(const std::string& key) const;
  std::string owner_;
  std::string where_;
  std::map<std::string, Value> values_;
  std::map<std::string, std::string> locations_;
};

/// The key in `candidates` closest to `key` by edit distance, if it is close enough to be
/// a plausible typo; empty otherwise.
std::string nearest(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace solvo
