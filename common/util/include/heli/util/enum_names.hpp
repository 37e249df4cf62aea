#pragma once
// One table per enum gives the names its values carry in files, logs and on the command line:
// to_string() reads it one way, the YAML loaders the other, and the error message of a bad
// name lists it, so the three can never disagree.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace heli::util {

/// One row of an enum's name table.
template <typename E>
struct EnumName {
  E value;
  const char* name;
};

/// `value`'s name in `table`; "?" for a value that has no row (a corrupt enumerator).
template <typename E, std::size_t N>
constexpr const char* name_of(const EnumName<E> (&table)[N], E value) noexcept {
  for (const EnumName<E>& row : table) {
    if (row.value == value) return row.name;
  }
  return "?";
}

/// The value named `name` in `table`, nullopt if no row has that name.
template <typename E, std::size_t N>
constexpr std::optional<E> value_of(const EnumName<E> (&table)[N], std::string_view name) noexcept {
  for (const EnumName<E>& row : table) {
    if (name == row.name) return row.value;
  }
  return std::nullopt;
}

/// "a, b, c": the names `table` accepts, for an error message.
template <typename E, std::size_t N>
std::string names_list(const EnumName<E> (&table)[N]) {
  std::string out;
  for (const EnumName<E>& row : table) {
    if (!out.empty()) out += ", ";
    out += row.name;
  }
  return out;
}

}  // namespace heli::util
