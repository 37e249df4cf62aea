#include "heli/control/presets.hpp"

namespace heli::control {
namespace {

// Paper section 4.1 constants.
constexpr double kPaperTdR0Factor = 0.0001;       // r0 = 0.0001 / h^2
constexpr double kPaperBeta1Factor = 1.0;         // beta1 = 1 / h
constexpr double kPaperBeta2Factor = 1.0 / 3.0;   // beta2 = 1 / (3 h^2)
constexpr double kPaperBeta3Factor = 1.0 / 32.0;  // beta3 = 1 / (32 h^3)
constexpr double kPaperDelta = 0.0001;            // delta_i
constexpr double kPaperR1Factor = 0.5;            // r1 = 0.5 / h^2
constexpr double kPaperH1Factor = 5.0;            // h1 = 5 h

ChannelParams paper_channel(double h) {
  ChannelParams c;
  c.td.r = kPaperTdR0Factor / (h * h);
  c.td.h_s = h;
  c.eso.type = EsoType::kNonlinear;
  c.eso.beta1 = kPaperBeta1Factor / h;
  c.eso.beta2 = kPaperBeta2Factor / (h * h);
  c.eso.beta3 = kPaperBeta3Factor / (h * h * h);
  c.eso.delta = kPaperDelta;
  c.eso.b0 = 1.0;
  c.nlsef.type = NlsefType::kFhan;
  c.nlsef.r1 = kPaperR1Factor / (h * h);
  c.nlsef.h1_s = kPaperH1Factor * h;
  c.nlsef.c = 1.0;
  c.nlsef.literal_paper_sign = false;
  c.u_limit = kPaperULimit;
  c.reference_feedforward = false;  // eq 23 has none
  return c;
}

}  // namespace

AdrcParams paper_preset(double h_s) {
  AdrcParams p;
  p.preset_name = "paper";
  p.h_s = h_s;
  p.roll = paper_channel(h_s);
  p.pitch = paper_channel(h_s);
  p.yaw = paper_channel(h_s);
  return p;
}

ChannelParams linear_channel(double h_s, double wc_radps, double omega0_radps, double td_r,
                             double u_limit, bool reference_feedforward) {
  ChannelParams c;
  c.td.r = td_r;
  c.td.h_s = h_s;
  c.eso = linear_eso_from_bandwidth(omega0_radps, 1.0);
  c.nlsef.type = NlsefType::kLinear;
  c.nlsef.kp = wc_radps * wc_radps;
  c.nlsef.kd = 2.0 * wc_radps;
  c.u_limit = u_limit;
  c.reference_feedforward = reference_feedforward;
  return c;
}

}  // namespace heli::control
