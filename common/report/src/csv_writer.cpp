#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "heli/report/report.hpp"

namespace heli::report {
namespace {

constexpr const char* kAxes[3] = {"roll", "pitch", "yaw"};
constexpr const char* kInputs[4] = {"collective", "lon_cyclic", "lat_cyclic", "pedal"};

void add3(std::vector<std::string>& cols, const std::string& prefix, const std::string& unit) {
  for (const char* a : kAxes) cols.push_back(prefix + "_" + a + "_" + unit);
}

// Appends printf output to buf[at..n); returns the new length (n on overflow: truncated).
template <typename... Args>
std::size_t put(char* buf, std::size_t n, std::size_t at, const char* fmt, Args... args) {
  if (at >= n) return n;
  const int w = std::snprintf(buf + at, n - at, fmt, args...);
  if (w < 0) return n;
  return at + static_cast<std::size_t>(w) >= n ? n : at + static_cast<std::size_t>(w);
}

}  // namespace

std::vector<std::string> csv_columns() {
  std::vector<std::string> c{"t_s"};
  add3(c, "ref", "rad");
  add3(c, "ref_shaped", "rad");
  add3(c, "ref_shaped_rate", "radps");
  add3(c, "angle", "rad");
  add3(c, "euler_rate", "radps");
  add3(c, "body_rate", "radps");  // p, q, r under the roll/pitch/yaw names
  add3(c, "measured", "rad");
  add3(c, "angle_est", "rad");
  add3(c, "rate_est", "radps");
  add3(c, "disturbance_est", "radps2");
  add3(c, "u0", "radps2");
  add3(c, "u", "radps2");
  for (const char* i : kInputs) c.push_back(std::string("cmd_") + i + "_rad");
  for (const char* i : kInputs) c.push_back(std::string("servo_") + i + "_rad");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("dist_torque_") + a + "_nm");
  return c;
}

std::string csv_header_line() {
  std::string line;
  const auto cols = csv_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) line += (i ? "," : "") + cols[i];
  return line + "\n";
}

std::size_t format_csv_row(const sim::Row& r, char* buf, std::size_t n) noexcept {
  std::size_t at = put(buf, n, 0, "%.6f", r.t_s);
  for (const sim::Vec3a* v : {&r.reference, &r.ref_shaped, &r.ref_shaped_rate, &r.angle,
                              &r.euler_rate, &r.body_rate, &r.measured, &r.angle_est, &r.rate_est,
                              &r.disturbance_est, &r.u0, &r.u, &r.disturbance_torque}) {
    if (v == &r.disturbance_torque) {
      for (double x : r.command) at = put(buf, n, at, ",%.9g", x);
      for (double x : r.servo) at = put(buf, n, at, ",%.9g", x);
    }
    at = put(buf, n, at, ",%.9g,%.9g,%.9g", (*v)[0], (*v)[1], (*v)[2]);
  }
  at = put(buf, n, at, "\n");
  return at >= n ? 0 : at;
}

void write_csv(const std::string& path, const std::vector<sim::Row>& rows) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  std::fputs(csv_header_line().c_str(), f.get());
  char line[kCsvRowMax];
  for (const sim::Row& r : rows) {
    const std::size_t n = format_csv_row(r, line, sizeof line);
    std::fwrite(line, 1, n, f.get());
  }
  // Close by hand: the final flush happens in fclose, and a full disk shows up only there.
  const bool failed = std::ferror(f.get()) != 0;
  if (std::fclose(f.release()) != 0 || failed) {
    throw std::runtime_error(path + ": write error: " + std::strerror(errno));
  }
}

}  // namespace heli::report
