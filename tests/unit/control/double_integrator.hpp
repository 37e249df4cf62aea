#pragma once
// The plant the ESO and channel tests observe and control: y'' = u + w with a constant w unknown
// to the controller, advanced exactly over one step h (zero-order hold on u).
namespace heli::control::testing {

struct DoubleIntegrator {
  double h_s{0.001};        ///< step [s]
  double disturbance{0.0};  ///< w [rad/s^2]
  double y{0.0};            ///< [rad]
  double ydot{0.0};         ///< [rad/s]
  void step(double u) {
    const double a = u + disturbance;
    y += h_s * ydot + 0.5 * h_s * h_s * a;
    ydot += h_s * a;
  }
};

}  // namespace heli::control::testing
