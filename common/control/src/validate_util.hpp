#pragma once
// Private helpers that build validate() messages in the house form
// "<field path>: got <value>, accepted: <rule>".
#include <stdexcept>
#include <string>

namespace heli::control::detail {

/// "a.b" from a prefix and a field name (either may be empty).
std::string join(const std::string& path, const std::string& field);
/// The value printed with enough digits to be recognisable (e.g. 1e-05, nan, -inf).
std::string show(double value);
[[noreturn]] void fail(const std::string& field_path, double value, const std::string& accepted);
/// Throws unless value is finite and > 0.
void require_positive(const std::string& field_path, double value);
/// Throws unless value is finite and >= 0.
void require_non_negative(const std::string& field_path, double value);
/// Throws unless value is finite.
void require_finite(const std::string& field_path, double value);

}  // namespace heli::control::detail
