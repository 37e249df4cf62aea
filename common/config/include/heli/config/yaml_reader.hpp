#pragma once
// Reading YAML with errors an engineer can act on: every error names the file, the field path,
// the value found and what is accepted. Loaders parse with this, then call the library's own
// validate() and prefix its message with the file name.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "heli/util/enum_names.hpp"

namespace heli::config {

/// A configuration error whose message is complete ("file: field: got X, accepted Y").
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A YAML mapping (or scalar) at a known path inside a known file.
class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string path);

  /// Loads a file; throws ConfigError naming the file on I/O or syntax errors.
  static YamlNode load_file(const std::string& file);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  /// Child mapping/sequence/scalar; throws if missing.
  YamlNode child(const std::string& key) const;
  /// Elements of a sequence; throws if this is not a sequence.
  std::vector<YamlNode> elements() const;

  /// Finite number; throws if missing, not a number or not finite.
  double number(const std::string& key) const;
  double number_or(const std::string& key, double fallback) const;
  /// Number in [lo, hi]; the message states the accepted range.
  double number_in(const std::string& key, double lo, double hi) const;
  double number_in_or(const std::string& key, double lo, double hi, double fallback) const;
  /// Integer (no fraction) in [lo, hi].
  long long integer_in(const std::string& key, long long lo, long long hi) const;
  long long integer_in_or(const std::string& key, long long lo, long long hi,
                          long long fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  /// A string that must be one of `accepted`.
  std::string choice(const std::string& key, std::initializer_list<const char*> accepted) const;
  std::string choice_or(const std::string& key, std::initializer_list<const char*> accepted,
                        const std::string& fallback) const;
  /// The enumerator whose name in `table` the string at `key` is; throws naming the others.
  template <typename E, std::size_t N>
  E choice(const std::string& key, const util::EnumNames<E, N>& table) const {
    const std::string v = string(key);
    if (const std::optional<E> e = util::value_of(table, v)) return *e;
    fail(key, "got '" + v + "', accepted: " + util::names_list(table));
  }
  template <typename E, std::size_t N>
  E choice_or(const std::string& key, const util::EnumNames<E, N>& table, E fallback) const {
    return has(key) ? choice(key, table) : fallback;
  }
  /// This node's own scalar as a finite number (for sequence elements).
  double as_number() const;
  /// This node's own scalar as text (for sequence elements).
  std::string as_string() const;

  /// Throws if the mapping holds a key not in `known` (catches typos such as 'colective').
  void expect_only(std::initializer_list<const char*> known) const;

  /// "file: path.key: message" for errors found after parsing (e.g. by validate()).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::string where(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// Rethrows a library validation error (std::invalid_argument naming the field) as a
/// ConfigError prefixed with the file.
[[noreturn]] void rethrow_with_file(const std::string& file, const std::exception& e);

}  // namespace heli::config
