#pragma once
// Checks on a YAML file that yaml-cpp 0.7 does not make: the bytes are UTF-8, and no mapping
// holds a key twice (yaml-cpp keeps both entries and node[key] returns the first, so a second
// `duration_s:` further down would be silently ignored). YamlNode::load_file runs both.
#include <yaml-cpp/yaml.h>

#include <string>

namespace heli::config {

/// Throws ConfigError "file: line L, column C: invalid UTF-8 (byte 0xNN), accepted: UTF-8 text"
/// at the first byte of `text` that does not start or continue a well-formed UTF-8 sequence
/// (overlong forms, surrogates and code points above U+10FFFF included). Column counts bytes.
void check_utf8(const std::string& file, const std::string& text);

/// Throws ConfigError "file: path.key: given twice (lines A and B), accepted: each field once"
/// for the first mapping in `root` (at any depth, inside lists too) that holds the same scalar
/// key twice. Nodes shared through YAML aliases are visited once.
void check_unique_keys(const std::string& file, const YAML::Node& root);

}  // namespace heli::config
