#include <gtest/gtest.h>

#include <cmath>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"

using namespace acyclic;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

// URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll), checked against a hand-composed rotation.
TEST(Se3, RpyFollowsUrdf) {
  const Mat3 R = rotationFromRpy(Vec3(0.3, -0.2, 1.1));
  const Mat3 expected = (Eigen::AngleAxisd(1.1, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()) *
                         Eigen::AngleAxisd(0.3, Vec3::UnitX()))
                            .toRotationMatrix();
  EXPECT_TRUE(R.isApprox(expected, 1e-15));
  // A yaw of 90 degrees turns x into y.
  EXPECT_TRUE((rotationFromRpy(Vec3(0, 0, kPi / 2)) * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-15));
}

TEST(Se3, RpyRoundTripAndGimbalLock) {
  Rng rng(11);
  for (int i = 0; i < 500; ++i) {
    const Vec3 rpy(rng.uniform(-kPi, kPi), rng.uniform(-kPi / 2 + 1e-3, kPi / 2 - 1e-3), rng.uniform(-kPi, kPi));
    EXPECT_TRUE(rpyFromRotation(rotationFromRpy(rpy)).isApprox(rpy, 1e-9)) << rpy.transpose();
  }
  // At pitch = +-pi/2 only yaw -+ roll is defined: roll is set to 0 and the rotation is kept.
  for (double pitch : {kPi / 2, -kPi / 2}) {
    const Mat3 R = rotationFromRpy(Vec3(0.4, pitch, -0.7));
    const Vec3 rpy = rpyFromRotation(R);
    EXPECT_EQ(rpy.x(), 0.0);
    EXPECT_NEAR(rpy.y(), pitch, 1e-9);
    EXPECT_TRUE(rotationFromRpy(rpy).isApprox(R, 1e-9)) << rpy.transpose();
  }
}

// Quaternions are (x, y, z, w) in files; Eigen's constructor is (w, x, y, z).
TEST(Se3, QuaternionCoefficientOrder) {
  const Quat q = quatFromXyzw(Vec4(0, 0, std::sin(0.25), std::cos(0.25)));
  EXPECT_NEAR(q.w(), std::cos(0.25), 1e-15);
  EXPECT_NEAR(q.z(), std::sin(0.25), 1e-15);
  EXPECT_TRUE(xyzwFromQuat(q).isApprox(Vec4(0, 0, std::sin(0.25), std::cos(0.25))));
  const Iso3 X = makeIso(Vec3(1, 2, 3), q);
  EXPECT_TRUE(X.translation().isApprox(Vec3(1, 2, 3)));
  EXPECT_TRUE(X.linear().isApprox(rotationFromRpy(Vec3(0, 0, 0.5)), 1e-15));
}

TEST(Se3, ExpLogAndHat) {
  Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    Vec3 w(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    w *= rng.uniform(0, 3.1) / w.norm();  // angle below pi: log is the inverse of exp
    const Mat3 R = expSO3(w);
    EXPECT_TRUE((R.transpose() * R).isApprox(Mat3::Identity(), 1e-12));
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(logSO3(R).isApprox(w, 1e-9)) << w.transpose();
    const Vec3 u(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    EXPECT_TRUE((hat(w) * u).isApprox(w.cross(u), 1e-15));
  }
  EXPECT_TRUE(expSO3(Vec3::Zero()).isApprox(Mat3::Identity()));
  EXPECT_TRUE(logSO3(Mat3::Identity()).isZero(1e-15));
  // A half turn: angle pi, the axis up to sign.
  const Vec3 half = logSO3(expSO3(Vec3(0, 0, kPi)));
  EXPECT_NEAR(half.norm(), kPi, 1e-12);
  EXPECT_NEAR(std::abs(half.z()), kPi, 1e-12);
}
