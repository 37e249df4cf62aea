#include <cerrno>
#include <charconv>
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

// Appends `sep` then v as printf's "%.{precision}{g|f}" would print it, to buf[at..n); returns
// the new length (n on overflow: truncated). std::to_chars with a precision is specified as
// printf's conversion in the "C" locale, so the text is byte for byte printf's, at a fraction of
// its cost (glibc's printf was a third of heli-sim's writer thread).
std::size_t put(char* buf, std::size_t n, std::size_t at, char sep, double v,
                std::chars_format format, int precision) noexcept {
  if (at >= n) return n;
  if (sep != '\0') buf[at++] = sep;
  const auto r = std::to_chars(buf + at, buf + n, v, format, precision);
  if (r.ec != std::errc()) return n;
  return static_cast<std::size_t>(r.ptr - buf);
}

/// The columns' precision: 9 significant digits (doubles to ~1e-9 relative); time in us.
constexpr int kDigits = 9;
constexpr int kTimeDecimals = 6;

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
  constexpr auto kG = std::chars_format::general;
  std::size_t at = put(buf, n, 0, '\0', r.t_s, std::chars_format::fixed, kTimeDecimals);
  for (const sim::Vec3a* v : {&r.reference, &r.ref_shaped, &r.ref_shaped_rate, &r.angle,
                              &r.euler_rate, &r.body_rate, &r.measured, &r.angle_est, &r.rate_est,
                              &r.disturbance_est, &r.u0, &r.u, &r.disturbance_torque}) {
    if (v == &r.disturbance_torque) {
      for (double x : r.command) at = put(buf, n, at, ',', x, kG, kDigits);
      for (double x : r.servo) at = put(buf, n, at, ',', x, kG, kDigits);
    }
    for (double x : *v) at = put(buf, n, at, ',', x, kG, kDigits);
  }
  if (at >= n) return 0;
  buf[at++] = '\n';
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
