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

}  // namespace

std::vector<std::string> csv_columns() {
  std::vector<std::string> c{"t_s"};
  add3(c, "ref", "rad");
  add3(c, "td_v1", "rad");
  add3(c, "td_v2", "radps");
  add3(c, "angle", "rad");
  add3(c, "euler_rate", "radps");
  add3(c, "body_rate", "radps");  // p, q, r under the roll/pitch/yaw names
  add3(c, "measured", "rad");
  add3(c, "eso_z1", "rad");
  add3(c, "eso_z2", "radps");
  add3(c, "eso_z3", "radps2");
  add3(c, "u0", "radps2");
  add3(c, "u", "radps2");
  for (const char* i : kInputs) c.push_back(std::string("cmd_") + i + "_rad");
  for (const char* i : kInputs) c.push_back(std::string("servo_") + i + "_rad");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("dist_torque_") + a + "_nm");
  return c;
}

void write_csv(const std::string& path, const std::vector<sim::Row>& rows) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  const auto cols = csv_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    std::fprintf(f.get(), "%s%s", i ? "," : "", cols[i].c_str());
  }
  std::fputc('\n', f.get());
  auto put3 = [&](const sim::Vec3a& v) {
    std::fprintf(f.get(), ",%.9g,%.9g,%.9g", v[0], v[1], v[2]);
  };
  for (const sim::Row& r : rows) {
    std::fprintf(f.get(), "%.6f", r.t_s);
    for (const sim::Vec3a* v : {&r.reference, &r.td_v1, &r.td_v2, &r.angle, &r.euler_rate,
                                &r.body_rate, &r.measured, &r.z1, &r.z2, &r.z3, &r.u0, &r.u}) {
      put3(*v);
    }
    for (double v : r.command) std::fprintf(f.get(), ",%.9g", v);
    for (double v : r.servo) std::fprintf(f.get(), ",%.9g", v);
    put3(r.disturbance_torque);
    std::fputc('\n', f.get());
  }
  // Close by hand: the final flush happens in fclose, and a full disk shows up only there.
  const bool failed = std::ferror(f.get()) != 0;
  if (std::fclose(f.release()) != 0 || failed) {
    throw std::runtime_error(path + ": write error: " + std::strerror(errno));
  }
}

}  // namespace heli::report
