#include "heli/control/adrc_channel.hpp"

#include <algorithm>
#include <cmath>

#include "validate_util.hpp"

namespace heli::control {
namespace {

/// The channel input's true gain in the controller's own model [-]: U [rad/s^2] is mapped to
/// the actuators through G^-1 of the nominal model, so the nominal plant answers it one to one.
constexpr double kNominalInputGain = 1.0;

}  // namespace

void validate(const ChannelParams& p, double h_s, const std::string& path) {
  using detail::join;
  validate(p.td, join(path, "td"));
  validate(p.eso, h_s, join(path, "eso"));
  validate(p.nlsef, join(path, "nlsef"));
  detail::require_positive(join(path, "u_limit"), p.u_limit);
  detail::require_non_negative(join(path, "input_lag_s"), p.input_lag_s);
  if (p.delay_compensation && p.eso.type != EsoType::kRateAided && !p.eso.current_measurement) {
    throw std::invalid_argument(
        join(path, "delay_compensation") +
        ": got true with an ESO that is corrected with the previous measurement (eq 23), "
        "accepted: true only with eso.type rate_aided or eso.current_measurement: true");
  }
}

void AdrcChannel::configure(const ChannelParams& p, double h_s, const std::string& path) {
  validate(p, h_s, path);
  params_ = p;
  lag_h_s_ = -1.0;  // the cached lag coefficient belongs to the old parameters
  td_.configure(p.td);
  eso_.configure(p.eso);
  reset(0.0);
}

void AdrcChannel::reset(double y0) noexcept {
  td_.reset(y0, 0.0);
  eso_.reset(y0, 0.0, 0.0);
  has_pending_ = false;
  pending_y_ = y0;
  pending_u_ = 0.0;
  pending_h_s_ = 0.0;
  lagged_u_ = 0.0;
  model_x_ = y0;
  model_v_ = 0.0;
  model_a_ = 0.0;
  reference_rate_ = 0.0;
  reference_acceleration_ = 0.0;
  u_hist_.fill(0.0);
  h_hist_.fill(0.0);
  step_ = 0;
  eso_step_ = 0;
  z1_now_ = y0;
  z2_now_ = 0.0;
  z3_now_ = 0.0;
  telemetry_ = ChannelTelemetry{y0, 0.0, y0, 0.0, 0.0, 0.0, 0.0};
}

double AdrcChannel::lag_coefficient(double h_s) noexcept {
  // Exact zero-order-hold discretisation of tau x' = u - x over one step, cached: h changes
  // only if the caller's step does.
  if (h_s != lag_h_s_) {
    lag_h_s_ = h_s;
    lag_alpha_ = 1.0 - std::exp(-h_s / params_.input_lag_s);
  }
  return lag_alpha_;
}

double AdrcChannel::acceleration_estimate() const noexcept {
  // z3 of the measurement's time, not moved over its delay as the law's z3_now_ is: the caller's
  // lead extrapolates the measured body rate, which is as old. Measured (control study, +20 ms
  // of sensor delay, 50 seeds): z3_now_ here raised the roll torque IAE from 0.128 to 0.22
  // deg·s and the pitch one at +10 ms from 0.469 to 0.505.
  const double u_now = params_.input_lag_s > 0.0 ? lagged_u_ : pending_u_;
  return eso_.z3() + params_.eso.b0 * u_now;
}

void AdrcChannel::observe_delayed(double measured, double measured_rate,
                                  std::int64_t delay_steps) noexcept {
  const std::int64_t d = std::clamp<std::int64_t>(delay_steps, 0, kMaxCompensatedDelaySteps);
  // The ring holds the inputs of steps step_ - kHistory + 1 .. step_ - 1; an ESO older than
  // that (a measurement held for longer) restarts its prediction from the oldest one kept.
  eso_step_ = std::max(eso_step_, step_ - static_cast<std::int64_t>(kHistory) + 1);
  const std::int64_t measured_at = step_ - d;
  if (measured_at > eso_step_) {
    for (std::int64_t j = eso_step_; j < measured_at - 1; ++j) {
      eso_.predict(u_hist_[slot(j)], h_hist_[slot(j)]);
    }
    const std::size_t last = slot(measured_at - 1);
    eso_.advance(measured, measured, measured_rate, u_hist_[last], h_hist_[last]);
    eso_step_ = measured_at;
  }
  // The prediction to the present cannot use b0: with b0 << 1, z3 holds most of the input's
  // effect (z3 = f + (b - b0) U), and held over the delay it would feed the past input back,
  // 1/b0 times amplified (a 10 Hz limit cycle at 5 ms of delay). Over the horizon the input acts
  // with the nominal model's gain instead (U is the acceleration G^-1 was built for: b = 1),
  // and z3 is moved by the (1 - b0) share of the input change since the measurement.
  const double u_measured = u_hist_[slot(eso_step_ - 1)];
  const double accel_measured = eso_.z3() + params_.eso.b0 * u_measured;
  z1_now_ = eso_.z1();
  z2_now_ = eso_.z2();
  z3_now_ = eso_.z3();
  for (std::int64_t j = eso_step_; j < step_; ++j) {
    const double h = h_hist_[slot(j)];
    z1_now_ += h * z2_now_;
    z2_now_ += h * (accel_measured + kNominalInputGain * (u_hist_[slot(j)] - u_measured));
  }
  if (step_ > eso_step_) {
    z3_now_ += (kNominalInputGain - params_.eso.b0) * (u_hist_[slot(step_ - 1)] - u_measured);
  }
}

double AdrcChannel::update(double reference, double measured, double h_s, double measured_rate,
                           std::int64_t delay_steps) noexcept {
  // Finish eq 23 for the previous sample: z(k) from z(k-1), y(k-1) and the applied U(k-1)
  // (current-measurement form: from z(k-1), U(k-1) and y(k)).
  if (has_pending_) {
    double u_seen = pending_u_;
    if (params_.input_lag_s > 0.0) {
      lagged_u_ += lag_coefficient(pending_h_s_) * (pending_u_ - lagged_u_);
      u_seen = lagged_u_;
    }
    if (params_.delay_compensation) {
      u_hist_[slot(step_ - 1)] = u_seen;
      h_hist_[slot(step_ - 1)] = pending_h_s_;
    } else {
      eso_.advance(pending_y_, measured, measured_rate, u_seen, pending_h_s_);
    }
  }
  if (params_.delay_compensation) {
    observe_delayed(measured, measured_rate, delay_steps);
  } else {
    z1_now_ = eso_.z1();
    z2_now_ = eso_.z2();
    z3_now_ = eso_.z3();
  }

  // U(k) from z(k) and v(k) (eq 23, corrected sign of eq 18; see nlsef.hpp).
  const bool lagged = params_.input_lag_s > 0.0;
  const double e1 = (lagged ? model_x_ : td_.v1()) - z1_now_;
  const double e2 = (lagged ? model_v_ : td_.v2()) - z2_now_;
  const double td_acc = td_.acceleration(reference);
  const double u_ff = params_.reference_feedforward ? td_acc : 0.0;
  const double u0 = nlsef(params_.nlsef, e1, e2) + u_ff;
  const double u_raw = (u0 - z3_now_) / params_.eso.b0;
  const double u = std::clamp(u_raw, -params_.u_limit, params_.u_limit);

  telemetry_ = ChannelTelemetry{td_.v1(), td_.v2(), z1_now_, z2_now_, z3_now_, u0, u};
  reference_rate_ = lagged ? model_v_ : td_.v2();
  reference_acceleration_ = lagged ? model_a_ : td_acc;

  // v(k+1) from v0(k) (eq 11), and the reference model one step on, in the same Euler order.
  td_.advance(td_acc, h_s);
  if (lagged) {
    model_x_ += h_s * model_v_;
    model_v_ += h_s * model_a_;
    model_a_ += lag_coefficient(h_s) * (td_acc - model_a_);
  }

  has_pending_ = true;
  pending_y_ = measured;
  pending_u_ = u;  // replaced by observe_applied() when the caller saturates further
  pending_h_s_ = h_s;
  ++step_;
  return u;
}

}  // namespace heli::control
