#pragma once
// Parameter sets built in code. The shipped YAML presets (deploy/config/controller/) are the
// ones to fly; these are the rules they are derived from.
#include "heli/control/adrc.hpp"

namespace heli::control {

/// Exactly the paper's section 4.1 rules for step h_s [s], on all three channels:
/// TD r0 = 0.0001/h^2, fhan filter step h; NLESO beta1 = 1/h, beta2 = 1/(3h^2), beta3 = 1/(32h^3),
/// delta = 0.0001; NLSEF fhan form with r1 = 0.5/h^2, h1 = 5h, c = 1, with the stabilising sign
/// (defect 1); u_limit kPaperULimit (effectively unlimited; the paper states no bound).
/// Note (defect 2): this NLESO self-oscillates; see the ESO unit test.
AdrcParams paper_preset(double h_s);

/// The paper gives no U bound; this is large enough never to act before the actuator limits.
constexpr double kPaperULimit = 1e6;  // [rad/s^2]

/// A bandwidth-parameterised linear channel (Gao 2003): linear ESO at omega0, linear NLSEF
/// kp = wc^2, kd = 2 wc, TD speed factor td_r [rad/s^2] with fhan filter step h_s, |U| <= u_limit
/// [rad/s^2], optional TD-acceleration feed-forward (ChannelParams::reference_feedforward).
ChannelParams linear_channel(double h_s, double wc_radps, double omega0_radps, double td_r,
                             double u_limit, bool reference_feedforward = false);

}  // namespace heli::control
