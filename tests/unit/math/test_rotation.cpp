// unit.math.rotation: quaternion/Euler conventions of heli/math/rotation.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <heli/math/rotation.hpp>

namespace heli::math {
namespace {

TEST(Rotation, GivenEulerGrid_WhenRoundTrippedThroughQuaternion_ThenAnglesRecovered) {
  // GIVEN roll, pitch, yaw on a grid away from the pitch singularity
  for (double roll = -3.0; roll <= 3.0; roll += 0.5) {
    for (double pitch = -1.4; pitch <= 1.4; pitch += 0.35) {
      for (double yaw = -3.0; yaw <= 3.0; yaw += 0.75) {
        // WHEN converted to a quaternion and back
        const Euler e = euler_from_quat(quat_from_euler(Euler{roll, pitch, yaw}));
        // THEN the same angles come back
        EXPECT_NEAR(e.roll_rad, roll, 1e-12);
        EXPECT_NEAR(e.pitch_rad, pitch, 1e-12);
        EXPECT_NEAR(e.yaw_rad, yaw, 1e-12);
      }
    }
  }
}

TEST(Rotation, GivenPureYaw_WhenBodyForwardRotated_ThenPointsAlongHeadingInNed) {
  // GIVEN 90 deg yaw WHEN body x is rotated into NED THEN it points east
  const Quat q = quat_from_euler(Euler{0.0, 0.0, kPi / 2.0});
  EXPECT_LT((q * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
}

TEST(Rotation, GivenPositivePitch_WhenBodyForwardRotated_ThenNosePointsUp) {
  // GIVEN 30 deg nose-up pitch WHEN body x is rotated THEN its NED z is negative (up)
  const Quat q = quat_from_euler(Euler{0.0, deg_to_rad(30.0), 0.0});
  EXPECT_NEAR((q * Vec3::UnitX()).z(), -0.5, 1e-15);
}

TEST(Rotation, GivenPositiveRoll_WhenBodyRightRotated_ThenRightSidePointsDown) {
  // GIVEN 30 deg right roll WHEN body y is rotated THEN its NED z is positive (down)
  const Quat q = quat_from_euler(Euler{deg_to_rad(30.0), 0.0, 0.0});
  EXPECT_NEAR((q * Vec3::UnitY()).z(), 0.5, 1e-15);
}

TEST(Rotation, GivenAttitudeAndRates_WhenEulerRateMatrixApplied_ThenMatchesNumericalEulerRate) {
  // GIVEN an attitude and body rates
  const Euler e0{0.4, -0.3, 1.2};
  const Vec3 omega(0.7, -0.2, 0.5);
  const Quat q0 = quat_from_euler(e0);
  // WHEN the quaternion is propagated +-h with the exact rotation for constant body rates
  const double h = 1e-6;
  auto propagate = [&](double dt) {
    const Vec3 angle = omega * dt;
    return Quat(q0 * Quat(Eigen::AngleAxisd(angle.norm(), angle.normalized())));
  };
  const Euler ep = euler_from_quat(propagate(h));
  const Euler em = euler_from_quat(propagate(-h));
  const Vec3 numeric((ep.roll_rad - em.roll_rad) / (2 * h), (ep.pitch_rad - em.pitch_rad) / (2 * h),
                     (ep.yaw_rad - em.yaw_rad) / (2 * h));
  // THEN W(phi, theta) * omega (paper eqs 8-10) equals the numerical Euler rate
  const Vec3 analytic = euler_rate_matrix(e0.roll_rad, e0.pitch_rad) * omega;
  EXPECT_LT((numeric - analytic).norm(), 1e-7);
}

TEST(Rotation, GivenRates_WhenQuatDerivativeTaken_ThenMatchesFiniteDifference) {
  // GIVEN a quaternion and body rates
  const Quat q0 = quat_from_euler(Euler{-0.2, 0.5, 2.0});
  const Vec3 omega(1.0, 0.3, -0.8);
  // WHEN compared with the exact rotation over a small step
  const double h = 1e-7;
  const Vec3 angle = omega * h;
  const Quat q1 = q0 * Quat(Eigen::AngleAxisd(angle.norm(), angle.normalized()));
  const Eigen::Vector4d fd = (Eigen::Vector4d(q1.w(), q1.x(), q1.y(), q1.z()) -
                              Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z())) /
                             h;
  // THEN 0.5 q (x) [0, omega] matches
  EXPECT_LT((quat_derivative(q0, omega) - fd).norm(), 1e-6);
}

TEST(Rotation, GivenAttitudes_WhenBodyRateMatrixTimesEulerRateMatrix_ThenIdentity) {
  // GIVEN attitudes away from the pitch singularity; WHEN E(phi, theta) * W(phi, theta)
  // THEN it is the identity (E is W's inverse)
  for (double roll : {-2.5, -0.4, 0.0, 0.3, 1.2}) {
    for (double pitch : {-1.3, -0.2, 0.0, 0.5, 1.4}) {
      const Mat3 p = body_rate_matrix(roll, pitch) * euler_rate_matrix(roll, pitch);
      EXPECT_LT((p - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-12) << roll << " " << pitch;
      Mat3 w, e;
      euler_rate_matrices(roll, pitch, w, e);
      EXPECT_LT((w - euler_rate_matrix(roll, pitch)).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((e - body_rate_matrix(roll, pitch)).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(Rotation, GivenAngles_WhenWrapped_ThenInHalfOpenInterval) {
  // GIVEN angles beyond +-pi WHEN wrapped THEN they land in (-pi, pi]
  EXPECT_NEAR(wrap_pi(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(wrap_pi(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(7.0), 7.0 - 2.0 * kPi, 1e-12);
  EXPECT_NEAR(rad_to_deg(deg_to_rad(37.0)), 37.0, 1e-12);
}

}  // namespace
}  // namespace heli::math
