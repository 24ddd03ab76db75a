// Strict, line-aware reading of the project's YAML data files.
//
// Every data file (aircraft, platform, washout, scenario, input mapping) is read through
// YamlMap: a view on one mapping that remembers which keys were read, so that finish()
// can reject keys nobody asked for (a typo such as `mass_kgs` is an error, not a silently
// ignored line). Every error is a YamlError whose message reads
//     data/aircraft/c172p.yaml:12: mass.mass_kg: must be positive (got -3)
// naming the file, the line and the dotted key path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aw {

class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlList;

// A number as the messages about data files write it (iostream's default: 0.05, 1e+06).
std::string format_number(double v);

class YamlMap {
 public:
  // Parses a file; throws YamlError naming the file (and line) when it cannot be read, is
  // not a regular file or is over max_file_bytes, is not valid YAML, holds more than one
  // document, says a key twice in one mapping, or its top level is not a mapping.
  static YamlMap load_file(const std::filesystem::path& file);
  static constexpr std::uintmax_t max_file_bytes = 64u << 20;
  // Parses text as if it were the named file (for tests and embedded defaults).
  static YamlMap load_string(std::string_view text, std::string file_name);

  YamlMap(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);

  bool has(std::string_view key) const;

  // A required value; throws naming the key when absent or of the wrong type. Doubles
  // must be finite.
  template <class T>
  T get(std::string_view key) const;
  // An optional value with a default. An optional key given as null (`key: ~`, or `key:`
  // with nothing after it) takes the default too, and is not then an unknown key.
  template <class T>
  T get_or(std::string_view key, T fallback) const {
    mark_read(key);
    return has(key) ? get<T>(key) : fallback;
  }
  template <class T>
  std::optional<T> get_optional(std::string_view key) const {
    mark_read(key);
    if (!has(key)) return std::nullopt;
    return get<T>(key);
  }

  // Numbers with a range check: positive() > 0 (and at most at_most, when given: a bound
  // far past any real value catches a typo such as 1e308), non_negative() >= 0,
  // in_range() inclusive.
  double positive(std::string_view key) const;
  double positive(std::string_view key, double at_most) const;
  double non_negative(std::string_view key) const;
  double in_range(std::string_view key, double lo, double hi) const;

  // A fixed-length list of finite numbers, e.g. a position [x, y, z].
  template <std::size_t N>
  std::array<double, N> array(std::string_view key) const {
    const std::vector<double> v = numbers(key);
    if (v.size() != N) {
      fail(key,
           "expected a list of " + std::to_string(N) + " numbers, got " + std::to_string(v.size()));
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
    return out;
  }
  // The same, each number in [lo, hi]: a bound far past any real value (a position on an
  // airframe, an angle) catches a typo such as 1e9.
  template <std::size_t N>
  std::array<double, N> array(std::string_view key, double lo, double hi) const {
    const std::array<double, N> out = array<N>(key);
    for (std::size_t i = 0; i < N; ++i) {
      if (!(out[i] >= lo && out[i] <= hi)) fail_element(key, i, N, out[i], lo, hi);
    }
    return out;
  }
  // A list of finite numbers of any length.
  std::vector<double> numbers(std::string_view key) const;

  YamlMap map(std::string_view key) const;
  std::optional<YamlMap> optional_map(std::string_view key) const;
  YamlList list(std::string_view key) const;

  // The keys present, in file order (for maps whose keys are names, e.g. channels).
  std::vector<std::string> keys() const;

  // Rejects every key that no get/map/list call has read. Call once a struct is filled.
  void finish() const;
  // Rejects, before anything is read, the first key that is not one of `known`, listing
  // them: a misspelt key (`ẋ` for `x`) is then named as such instead of surfacing as the
  // required key it should have been.
  void expect_only(std::initializer_list<std::string_view> known) const;

  // Throws YamlError for a key of this map (at the key's line, or the map's if absent).
  [[noreturn]] void fail(std::string_view key, const std::string& why) const;
  // Throws YamlError for this map as a whole.
  [[noreturn]] void fail(const std::string& why) const;

  const std::string& file() const { return *file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  // The 1-based line of a key, or of this map when the key is absent.
  int line_of(std::string_view key) const;

 private:
  YAML::Node child(std::string_view key) const;  // marks the key as used
  void mark_read(std::string_view key) const;    // asked for, whether present or not
  std::string key_path(std::string_view key) const;
  [[noreturn]] void fail_element(std::string_view key, std::size_t index, std::size_t count,
                                 double value, double lo, double hi) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  std::shared_ptr<std::set<std::string, std::less<>>> used_;
};

// A sequence whose items are maps (e.g. the legs of a platform, the events of a scenario).
class YamlList {
 public:
  YamlList(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);
  std::size_t size() const { return node_.size(); }
  YamlMap map(std::size_t index) const;
  double number(std::size_t index) const;
  [[noreturn]] void fail(const std::string& why) const;

 private:
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
};

namespace detail {
[[noreturn]] void throw_at(const std::string& file, int line, const std::string& path,
                           const std::string& why);
int line_of(const YAML::Node& node);
// A scalar that is a string however it reads: written in quotes ('5', "0.3") or as a
// block (| or >), or tagged !!str. yaml-cpp would still convert it to a number. Numbers
// and booleans are to be written bare.
inline bool quoted(const YAML::Node& node) {
  return node.IsScalar() && (node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str");
}
}  // namespace detail

template <class T>
T YamlMap::get(std::string_view key) const {
  const YAML::Node n = child(key);
  if (!n) fail(key, "required key is missing");
  T value{};
  if constexpr (std::is_arithmetic_v<T>) {
    if (detail::quoted(n)) {
      detail::throw_at(*file_, detail::line_of(n), key_path(key),
                       "'" + n.Scalar() + "' is a string (in quotes, or tagged as one), not a " +
                           (std::is_same_v<T, bool> ? "true or false" : "number"));
    }
  }
  try {
    value = n.as<T>();
  } catch (const YAML::Exception&) {
    detail::throw_at(*file_, detail::line_of(n), key_path(key),
                     "cannot be read as the expected type (value '" +
                         (n.IsScalar() ? n.Scalar() : std::string("<not a scalar>")) + "')");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) {
      detail::throw_at(*file_, detail::line_of(n), key_path(key), "must be a finite number");
    }
  }
  return value;
}

}  // namespace aw
