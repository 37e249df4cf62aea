#pragma once
// One table per enum gives the names its values carry in files, logs and on the command line:
// to_string() reads it one way, the YAML loaders the other, and the error message of a bad
// name lists it, so the three can never disagree. The enums named here count from 0 in steps
// of 1 (the wire codes of heli/dds/codes.hpp among them), so a value is its name's index.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace heli::util {

/// The names of the values 0 .. N-1 of enum E, in order.
template <typename E, std::size_t N>
struct EnumNames {
  const char* names[N];
};

/// The table of E whose value k is called `names[k]`: enum_names<Fruit>("apple", "pear").
template <typename E, typename... Names>
constexpr EnumNames<E, sizeof...(Names)> enum_names(Names... names) noexcept {
  return {{names...}};
}

/// `value`'s name; "?" for a value past the table (a corrupt enumerator).
template <typename E, std::size_t N>
constexpr const char* name_of(const EnumNames<E, N>& table, E value) noexcept {
  const auto index = static_cast<std::size_t>(value);
  return index < N ? table.names[index] : "?";
}

/// The value called `name`, nullopt if no value has that name.
template <typename E, std::size_t N>
constexpr std::optional<E> value_of(const EnumNames<E, N>& table, std::string_view name) noexcept {
  for (std::size_t i = 0; i < N; ++i) {
    if (name == table.names[i]) return static_cast<E>(i);
  }
  return std::nullopt;
}

/// "a, b, c": the names `table` accepts, for an error message.
template <typename E, std::size_t N>
std::string names_list(const EnumNames<E, N>& table) {
  std::string out;
  for (const char* name : table.names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace heli::util
