#include "validate_util.hpp"

#include <cmath>
#include <sstream>

namespace heli::control::detail {

std::string join(const std::string& path, const std::string& field) {
  if (path.empty()) return field;
  if (field.empty()) return path;
  return path + "." + field;
}

std::string show(double value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

void fail(const std::string& field_path, double value, const std::string& accepted) {
  throw std::invalid_argument(field_path + ": got " + show(value) + ", accepted: " + accepted);
}

void require_positive(const std::string& field_path, double value) {
  if (!std::isfinite(value) || value <= 0.0) fail(field_path, value, "finite and > 0");
}

void require_non_negative(const std::string& field_path, double value) {
  if (!std::isfinite(value) || value < 0.0) fail(field_path, value, "finite and >= 0");
}

void require_finite(const std::string& field_path, double value) {
  if (!std::isfinite(value)) fail(field_path, value, "a finite number");
}

}  // namespace heli::control::detail
