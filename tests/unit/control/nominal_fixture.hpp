#pragma once
// The nominal model and actuator limits the controller unit tests fly on: X-Cell 60 inertias
// (Gavrilets 2001) and control moments of the right size, with cross-coupling.
#include "heli/control/controller_io.hpp"

namespace heli::control::testing {

inline NominalModel test_model() {
  NominalModel m;
  m.inertia_kgm2 = Vec3(0.18, 0.34, 0.28);  // X-Cell 60 (Gavrilets 2001)
  // Rows L, M, N; columns [pedal, lon, lat]; cyclic ~ (K_beta + T h) * 4.2 rad/rad, with some
  // cross-coupling so the decoupling is exercised.
  m.control_moment_nm_per_rad << 2.0, 5.0, 300.0,  //
      0.0, 280.0, -10.0,                           //
      25.0, 0.0, 0.0;
  m.trim_input_rad = Vec3(0.05, 0.01, -0.02);
  m.trim_collective_rad = 0.09;
  return m;
}

inline InputLimits wide_limits() {
  InputLimits l;
  l.min_rad = Vec3(-0.5, -0.3, -0.3);
  l.max_rad = Vec3(0.5, 0.3, 0.3);
  return l;
}

}  // namespace heli::control::testing
