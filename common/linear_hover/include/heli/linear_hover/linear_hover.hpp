#pragma once
// Attitude dynamics of a small helicopter linearised about hover: body rates driven by the
// tip-path-plane flapping (first-order, "hybrid" rotor-fuselage model of Mettler, Tischler and
// Kanade 2002), flapping driven by the cyclic servos, yaw by the pedal and the collective, and
// first-order rate-limited servos. Translation is not modelled: the helicopter is taken to hover
// in place, so the specific force is the one that holds it against gravity.
//
// Frames and units: body FRD, NED earth frame, ZYX Euler angles, SI units throughout; every
// linear term acts on the deviation from the trim point (trim attitude and trim command).
//
// State (12 entries):
//   kAngles 0..2  roll, pitch, yaw [rad] (absolute: trim angle + deviation)
//   kRates  3..5  body rates p, q, r [rad/s]
//   kFlap   6..7  flapping a1s, b1s relative to their trim value [rad]
//   kServo  8..11 actual blade pitch of collective, lon, lat cyclic, pedal [rad] (absolute)
#include <Eigen/Core>
#include <heli/math/rotation.hpp>

namespace heli::linear_hover {

constexpr int kStateSize = 12;
using State = Eigen::Matrix<double, kStateSize, 1>;
constexpr int kAngles = 0;
constexpr int kRates = 3;
constexpr int kFlap = 6;
constexpr int kServo = 8;
constexpr int kServoCount = 4;
/// Servo order inside kServo.., the order of the plant contract's blade_pitch_rad.
constexpr int kCollective = 0;
constexpr int kLonCyclic = 1;
constexpr int kLatCyclic = 2;
constexpr int kPedal = 3;

/// Blade pitch per channel [rad] in the contract's order (collective, lon, lat, pedal).
/// Signs as the contract: lon > 0 nose up, lat > 0 right roll, pedal > 0 nose left.
using Command = Eigen::Matrix<double, kServoCount, 1>;

struct Params {
  // Trim point: the hover this model is linearised about.
  double roll_trim_rad{0.0};              ///< hover roll attitude [rad]
  double pitch_trim_rad{0.0};             ///< hover pitch attitude [rad]
  Command trim_command{Command::Zero()};  ///< hover blade pitch per channel [rad]
  // Roll: p_dot = l_p p + l_r r + l_b b1s' + l_pedal pedal'
  double l_p_per_s{0.0};       ///< roll damping of the fuselage [1/s]
  double l_r_per_s{0.0};       ///< yaw-rate to roll coupling [1/s]
  double l_b_per_s2{0.0};      ///< roll acceleration per lateral flapping [1/s^2]
  double l_pedal_per_s2{0.0};  ///< roll acceleration per pedal (tail rotor above cg) [1/s^2]
  // Pitch: q_dot = m_q q + m_a a1s'
  double m_q_per_s{0.0};   ///< pitch damping of the fuselage [1/s]
  double m_a_per_s2{0.0};  ///< pitch acceleration per longitudinal flapping [1/s^2]
  // Yaw: r_dot = n_r r + n_pedal pedal' + n_collective collective'
  double n_r_per_s{0.0};            ///< yaw damping [1/s]
  double n_pedal_per_s2{0.0};       ///< yaw acceleration per pedal [1/s^2] (< 0: nose left)
  double n_collective_per_s2{0.0};  ///< yaw acceleration per collective (rotor torque) [1/s^2]
  // Flapping: a1s' dot = -q - a1s'/tau + a_lon/tau lon', b1s' dot = -p - b1s'/tau + b_lat/tau lat'
  double flap_time_constant_s{0.1};  ///< tip-path-plane time constant [s]
  double a_lon{0.0};                 ///< steady flapping per lon cyclic [rad/rad]
  double b_lat{0.0};                 ///< steady flapping per lat cyclic [rad/rad]
  // Servos and travel.
  double servo_time_constant_s{0.025};           ///< first-order servo lag [s]
  double servo_rate_limit_radps{6.0};            ///< blade-pitch rate limit [rad/s]
  Command command_min{Command::Constant(-1.0)};  ///< travel per channel [rad]
  Command command_max{Command::Constant(1.0)};   ///< travel per channel [rad]
  double gravity_mps2{9.81};                     ///< [m/s^2]
};

/// Throws std::invalid_argument naming the field (its path in the YAML file), the value and what
/// is accepted: every value finite; time constants, rate limit, gravity, l_b, m_a, a_lon,
/// b_lat > 0; n_pedal != 0; command_min < command_max with the trim command inside;
/// |trim angles| < 30 deg.
void validate(const Params& p);

/// The hover trim state: trim attitude at `yaw_rad`, rates and flapping deviation zero, servos
/// at the trim command.
State trim_state(const Params& p, double yaw_rad) noexcept;

/// x_dot = f(x, u) for the command `u` [rad] (clamped to the travel first). No allocation.
State derivative(const Params& p, const State& x, const Command& u) noexcept;

math::Euler attitude(const State& x) noexcept;
math::Vec3 rates(const State& x) noexcept;
/// What an ideal accelerometer reads while the helicopter hovers in place at attitude x:
/// -g expressed in body axes [m/s^2] (translation is not modelled).
math::Vec3 specific_force_body(const Params& p, const State& x) noexcept;

/// The model and its state; RK4 steps of a given size (the time loop lives outside).
class Plant {
 public:
  /// Validates (throws std::invalid_argument) and resets to the trim at yaw 0.
  void configure(const Params& p);
  void reset(const State& x0) noexcept { state_ = x0; }
  /// One RK4 step of dt_s [s] with the command held over the step. No allocation.
  void step(const Command& u, double dt_s) noexcept;
  const State& state() const noexcept { return state_; }
  const Params& params() const noexcept { return params_; }
  bool finite() const noexcept { return state_.allFinite(); }

 private:
  Params params_{};
  State state_{State::Zero()};
};

}  // namespace heli::linear_hover
