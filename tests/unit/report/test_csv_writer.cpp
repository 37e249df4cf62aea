// unit.report.csv_writer: timeseries.csv's rows are printf's "%.6f" and "%.9g", byte for byte,
// for any double (the recording's format does not depend on how it is produced).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "heli/report/report.hpp"

namespace heli::report {
namespace {

/// The row's values in timeseries.csv's column order (after t_s).
std::vector<double*> columns(sim::Row& r) {
  std::vector<double*> v;
  for (sim::Vec3a* a :
       {&r.reference, &r.ref_shaped, &r.ref_shaped_rate, &r.angle, &r.euler_rate, &r.body_rate,
        &r.measured, &r.angle_est, &r.rate_est, &r.disturbance_est, &r.u0, &r.u}) {
    for (double& x : *a) v.push_back(&x);
  }
  for (double& x : r.command) v.push_back(&x);
  for (double& x : r.servo) v.push_back(&x);
  for (double& x : r.disturbance_torque) v.push_back(&x);
  return v;
}

/// The row as printf prints it: the reference this test holds against format_csv_row.
std::string printf_row(sim::Row& r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", r.t_s);
  std::string s = buf;
  for (double* x : columns(r)) {
    std::snprintf(buf, sizeof buf, ",%.9g", *x);
    s += buf;
  }
  return s + "\n";
}

std::string formatted(const sim::Row& r) {
  char line[kCsvRowMax];
  const std::size_t n = format_csv_row(r, line, sizeof line);
  return std::string(line, n);
}

TEST(CsvWriter, GivenEdgeValues_WhenFormatted_ThenPrintfsText) {
  // GIVEN values where %g changes form, rounds up a digit, or prints no number
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> edges{0.0,
                                  -0.0,
                                  1.0,
                                  -1.0,
                                  0.1,
                                  1e-4,
                                  9.99999999e-5,
                                  1e-5,
                                  123456789.0,
                                  999999999.5,
                                  1e9,
                                  1e-300,
                                  4.9e-324,
                                  1.7976931348623157e308,
                                  inf,
                                  -inf,
                                  nan,
                                  -nan,
                                  0.00012345678949,
                                  2.5,
                                  3.14159265358979,
                                  -7.000000005e-7};
  const std::vector<double> times{0.0, 0.001, 19.9995, 1e6 + 0.0000005, 86400.0};
  sim::Row r;
  std::vector<double*> cols = columns(r);
  ASSERT_EQ(cols.size(), csv_columns().size() - 1);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    r.t_s = times[k % times.size()];
    for (std::size_t i = 0; i < cols.size(); ++i) *cols[i] = edges[(k + i) % edges.size()];
    // WHEN formatted THEN as printf prints it
    EXPECT_EQ(formatted(r), printf_row(r)) << "case " << k;
  }
}

TEST(CsvWriter, GivenRandomDoubles_WhenFormatted_ThenPrintfsText) {
  // GIVEN 2000 rows of doubles over 40 decades, both signs
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-20, 20);
  sim::Row r;
  std::vector<double*> cols = columns(r);
  for (int k = 0; k < 2000; ++k) {
    r.t_s = 0.001 * k;
    for (double* x : cols) *x = mantissa(rng) * std::pow(10.0, exponent(rng));
    // WHEN formatted THEN as printf prints it
    ASSERT_EQ(formatted(r), printf_row(r)) << "row " << k;
  }
}

TEST(CsvWriter, GivenATooSmallBuffer_WhenFormatted_ThenNothing) {
  // GIVEN a row and 20 bytes WHEN formatted THEN 0 (the caller names the overflow)
  sim::Row r;
  char line[20];
  EXPECT_EQ(format_csv_row(r, line, sizeof line), 0U);
}

}  // namespace
}  // namespace heli::report
