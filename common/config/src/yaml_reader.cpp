#include "heli/config/yaml_reader.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "heli/config/yaml_source.hpp"

namespace heli::config {
namespace {

std::string join_path(const std::string& path, const std::string& key) {
  if (path.empty()) return key;
  if (key.empty()) return path;
  return path + "." + key;
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  return "nothing";
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlNode YamlNode::load_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file + ": cannot open file");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw ConfigError(file + ": cannot read file");
  check_utf8(file, text);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw ConfigError(file + ": expected a YAML mapping at the top level");
    check_unique_keys(file, root);
    return YamlNode(root, file, "");
  } catch (const YAML::Exception& e) {
    std::ostringstream msg;
    msg << file << ": YAML syntax error at line " << (e.mark.line + 1) << ", column "
        << (e.mark.column + 1) << ": " << e.msg;
    throw ConfigError(msg.str());
  }
}

std::string YamlNode::where(const std::string& key) const {
  return file_ + ": " + join_path(path_, key);
}

void YamlNode::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(where(key) + ": " + message);
}

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YamlNode YamlNode::child(const std::string& key) const {
  if (!node_.IsMap()) fail("", "expected a mapping, got " + scalar_text(node_));
  if (!has(key)) fail(key, "missing (required)");
  return YamlNode(node_[key], file_, join_path(path_, key));
}

std::vector<YamlNode> YamlNode::elements() const {
  if (!node_.IsSequence()) fail("", "expected a list, got " + scalar_text(node_));
  std::vector<YamlNode> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) fail("", "expected text, got " + scalar_text(node_));
  return node_.Scalar();
}

double YamlNode::as_number() const {
  if (!node_.IsScalar()) fail("", "expected a number, got " + scalar_text(node_));
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("", "expected a number, got " + scalar_text(node_));
  }
  if (!std::isfinite(v)) fail("", "got " + scalar_text(node_) + ", accepted: a finite number");
  return v;
}

double YamlNode::number(const std::string& key) const {
  return child(key).as_number();
}

double YamlNode::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlNode::number_in(const std::string& key, double lo, double hi) const {
  const double v = number(key);
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "got " << v << ", accepted: " << lo << " to " << hi;
    fail(key, msg.str());
  }
  return v;
}

double YamlNode::number_in_or(const std::string& key, double lo, double hi, double fallback) const {
  return has(key) ? number_in(key, lo, hi) : fallback;
}

long long YamlNode::integer_in(const std::string& key, long long lo, long long hi) const {
  const YamlNode c = child(key);
  long long v = 0;
  try {
    v = c.node_.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a whole number, got " + scalar_text(c.node_));
  }
  if (v < lo || v > hi) {
    fail(key, "got " + std::to_string(v) + ", accepted: " + std::to_string(lo) + " to " +
                  std::to_string(hi));
  }
  return v;
}

long long YamlNode::integer_in_or(const std::string& key, long long lo, long long hi,
                                  long long fallback) const {
  return has(key) ? integer_in(key, lo, hi) : fallback;
}

bool YamlNode::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YamlNode c = child(key);
  try {
    return c.node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "got " + scalar_text(c.node_) + ", accepted: true or false");
  }
}

std::string YamlNode::string(const std::string& key) const {
  const YamlNode c = child(key);
  if (!c.node_.IsScalar()) fail(key, "expected text, got " + scalar_text(c.node_));
  return c.node_.Scalar();
}

std::string YamlNode::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string YamlNode::choice(const std::string& key,
                             std::initializer_list<const char*> accepted) const {
  const std::string v = string(key);
  std::string list;
  for (const char* a : accepted) {
    if (v == a) return v;
    list += list.empty() ? "" : ", ";
    list += a;
  }
  fail(key, "got '" + v + "', accepted: " + list);
}

std::string YamlNode::choice_or(const std::string& key, std::initializer_list<const char*> accepted,
                                const std::string& fallback) const {
  return has(key) ? choice(key, accepted) : fallback;
}

void YamlNode::expect_only(std::initializer_list<const char*> known) const {
  if (!node_.IsMap()) fail("", "expected a mapping, got " + scalar_text(node_));
  for (const auto& kv : node_) {
    // A list, mapping or empty key has no name: as<std::string>() would throw yaml-cpp's bare
    // "bad conversion" past every loader.
    if (!kv.first.IsScalar())
      fail("", "got " + scalar_text(kv.first) + " as a key, accepted: field names");
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    std::string list;
    for (const char* a : known) {
      ok = ok || k == a;
      list += list.empty() ? "" : ", ";
      list += a;
    }
    if (!ok) fail(k, "unknown field; accepted fields here: " + list);
  }
}

void rethrow_with_file(const std::string& file, const std::exception& e) {
  throw ConfigError(file + ": " + e.what());
}

}  // namespace heli::config
