#include "heli/control/adrc_channel.hpp"

#include <algorithm>
#include <cmath>

#include "validate_util.hpp"

namespace heli::control {

void validate(const ChannelParams& p, double h_s, const std::string& path) {
  using detail::join;
  validate(p.td, join(path, "td"));
  validate(p.eso, h_s, join(path, "eso"));
  validate(p.nlsef, join(path, "nlsef"));
  detail::require_positive(join(path, "u_limit"), p.u_limit);
  detail::require_non_negative(join(path, "input_lag_s"), p.input_lag_s);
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
  const double u_now = params_.input_lag_s > 0.0 ? lagged_u_ : pending_u_;
  return eso_.z3() + params_.eso.b0 * u_now;
}

double AdrcChannel::update(double reference, double measured, double h_s,
                           double measured_rate) noexcept {
  // Finish eq 23 for the previous sample: z(k) from z(k-1), y(k-1) and the applied U(k-1)
  // (current-measurement form: from z(k-1), U(k-1) and y(k)).
  if (has_pending_) {
    double u_seen = pending_u_;
    if (params_.input_lag_s > 0.0) {
      lagged_u_ += lag_coefficient(pending_h_s_) * (pending_u_ - lagged_u_);
      u_seen = lagged_u_;
    }
    eso_.advance(pending_y_, measured, measured_rate, u_seen, pending_h_s_);
  }

  // U(k) from z(k) and v(k) (eq 23, corrected sign of eq 18; see nlsef.hpp).
  const bool lagged = params_.input_lag_s > 0.0;
  const double e1 = (lagged ? model_x_ : td_.v1()) - eso_.z1();
  const double e2 = (lagged ? model_v_ : td_.v2()) - eso_.z2();
  const double td_acc = td_.acceleration(reference);
  const double u_ff = params_.reference_feedforward ? td_acc : 0.0;
  const double u0 = nlsef(params_.nlsef, e1, e2) + u_ff;
  const double u_raw = (u0 - eso_.z3()) / params_.eso.b0;
  const double u = std::clamp(u_raw, -params_.u_limit, params_.u_limit);

  telemetry_ = ChannelTelemetry{td_.v1(), td_.v2(), eso_.z1(), eso_.z2(), eso_.z3(), u0, u};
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
  return u;
}

}  // namespace heli::control
