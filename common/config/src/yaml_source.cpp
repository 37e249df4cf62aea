#include "heli/config/yaml_source.hpp"

#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <utility>

#include "heli/config/yaml_reader.hpp"

namespace heli::config {
namespace {

/// Length of the UTF-8 sequence starting at text[i], or 0 if it is malformed (RFC 3629 table 3:
/// the second byte's range depends on the first, which rules out overlong forms, UTF-16
/// surrogates U+D800..DFFF and code points above U+10FFFF).
std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
  const std::uint8_t b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t len = 0;
  std::uint8_t lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    len = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    len = 3;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    len = 4;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + len > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return len;
}

std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

using Mark = std::pair<int, int>;  // line, column of a container's first character

void check_node(const std::string& file, const YAML::Node& node, const std::string& path,
                std::set<Mark>& visited) {
  if (!node.IsMap() && !node.IsSequence()) return;
  // An alias is the same node again: checking it once is enough, and keeps a file of nested
  // aliases (each level naming the previous one twice) from costing 2^depth visits.
  if (!visited.insert({node.Mark().line, node.Mark().column}).second) return;
  if (node.IsSequence()) {
    std::size_t i = 0;
    for (const YAML::Node& element : node) {
      check_node(file, element, path + "[" + std::to_string(i++) + "]", visited);
    }
    return;
  }
  std::map<std::string, int> first_line;  // key -> its line (1-based)
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) continue;  // a list or mapping as a key: refused by the loaders
    const std::string& key = kv.first.Scalar();
    const int line = kv.first.Mark().line + 1;
    const auto [it, fresh] = first_line.emplace(key, line);
    if (!fresh) {
      throw ConfigError(file + ": " + child_path(path, key) + ": given twice (lines " +
                        std::to_string(it->second) + " and " + std::to_string(line) +
                        "), accepted: each field once");
    }
  }
  for (const auto& kv : node) {
    if (kv.first.IsScalar())
      check_node(file, kv.second, child_path(path, kv.first.Scalar()), visited);
  }
}

}  // namespace

void check_utf8(const std::string& file, const std::string& text) {
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = utf8_sequence_length(text, i);
    if (len == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x",
                    static_cast<unsigned>(static_cast<std::uint8_t>(text[i])));
      throw ConfigError(file + ": line " + std::to_string(line) + ", column " +
                        std::to_string(i - line_start + 1) + ": invalid UTF-8 (byte " + hex +
                        "), accepted: UTF-8 text");
    }
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
    i += len;
  }
}

void check_unique_keys(const std::string& file, const YAML::Node& root) {
  std::set<Mark> visited;
  check_node(file, root, "", visited);
}

}  // namespace heli::config
