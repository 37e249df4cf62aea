#include "heli/metrics/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "heli/metrics/percentile.hpp"

namespace heli::metrics {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPercentMax = 100.0;
}  // namespace

double rms(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum_sq = 0.0;
  for (double v : values) sum_sq += v * v;
  return std::sqrt(sum_sq / static_cast<double>(values.size()));
}

double max_abs(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double m = 0.0;
  for (double v : values) {
    if (std::isnan(v)) return kNaN;  // fmax would drop it and report a clean maximum
    m = std::max(m, std::fabs(v));
  }
  return m;
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double percentile(std::vector<double> values, double p) {
  if (!std::isfinite(p) || p < 0.0 || p > kPercentMax) {
    std::ostringstream msg;
    msg << "percentile p: got " << p << ", accepted: 0 to 100";
    throw std::invalid_argument(msg.str());
  }
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
               values.end());
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  return interpolated_percentile(values, p);
}

}  // namespace heli::metrics
