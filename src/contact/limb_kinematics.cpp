#include "acyclic/contact/limb_kinematics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "acyclic/core/error.hpp"
#include "acyclic/core/se3.hpp"

namespace acyclic {

LimbChain::LimbChain(const RobotModel& model, const Limb& limb) : limb_(&limb) {
  n_ = static_cast<int>(limb.joints.size());
  if (n_ < 1 || n_ > kMaxLimbJoints)
    throw Error("limb '" + limb.name + "': " + std::to_string(n_) + " joints, expected 1 to " +
                std::to_string(kMaxLimbJoints));
  lower_.resize(n_);
  upper_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const Joint& j = model.joint(limb.joints[static_cast<std::size_t>(i)]);
    if (j.type != JointType::Revolute && j.type != JointType::Continuous && j.type != JointType::Prismatic)
      throw Error("limb '" + limb.name + "': joint '" + j.name + "' is " + jointTypeName(j.type) +
                  ", expected revolute, continuous or prismatic");
    if (i > 0 && j.parent != limb.joints[static_cast<std::size_t>(i - 1)])
      throw Error("limb '" + limb.name + "': joint '" + j.name + "' is not a child of the previous chain joint");
    type_[i] = j.type == JointType::Prismatic ? 1 : 0;
    X_PJ_[i] = j.X_PJ;
    axis_[i] = j.axis;
    lower_[i] = j.lower;
    upper_[i] = j.upper;
  }
  const Joint& root = model.joint(limb.rootJoint);
  rootParent_ = root.parent;
  X_PL_ = root.X_PJ;
  const Frame& f = model.frame(limb.effectorFrame);
  if (f.joint != limb.joints.back())
    throw Error("limb '" + limb.name + "': the effector frame is not on the last chain joint's body");
  X_JE_ = f.X_JF;
  // Contact frame: z = contact normal, x = E's x made orthogonal to it (E's y if x is parallel).
  const Vec3 z = limb.contactNormal.normalized();
  Vec3 x = Vec3::UnitX() - Vec3::UnitX().dot(z) * z;
  if (x.norm() < 1e-6) x = Vec3::UnitY() - Vec3::UnitY().dot(z) * z;
  x.normalize();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  X_EC_ = makeIso(limb.effectorOffset, R);
}

void LimbChain::setBase(const Iso3& X_WP) { X_WP_ = X_WP; }

void LimbChain::update(const LimbVector& qLimb) {
  Iso3 X = X_WP_;
  for (int i = 0; i < n_; ++i) {
    X = X * X_PJ_[i];
    if (type_[i] == 1) {
      X.translation() += X.linear() * (axis_[i] * qLimb[i]);
    } else {
      X.linear() = X.linear() * Eigen::AngleAxisd(qLimb[i], axis_[i]).toRotationMatrix();
    }
    X_WJ_[i] = X;
  }
  X_WE_ = X * X_JE_;
  X_WC_ = X_WE_ * X_EC_;
}

void LimbChain::jacobian(LimbJacobian& J) const {
  J.resize(6, n_);
  const Vec3 p = X_WC_.translation();
  for (int i = 0; i < n_; ++i) {
    const Vec3 a = X_WJ_[i].linear() * axis_[i];
    if (type_[i] == 1) {
      J.col(i).head<3>() = a;
      J.col(i).tail<3>().setZero();
    } else {
      J.col(i).head<3>() = a.cross(p - X_WJ_[i].translation());
      J.col(i).tail<3>() = a;
    }
  }
}

void LimbChain::clamp(LimbVector& qLimb) const {
  for (int i = 0; i < n_; ++i) qLimb[i] = std::min(std::max(qLimb[i], lower_[i]), upper_[i]);
}

bool LimbChain::withinLimits(const LimbVector& qLimb, double tol) const {
  for (int i = 0; i < n_; ++i) {
    if (!(qLimb[i] >= lower_[i] - tol && qLimb[i] <= upper_[i] + tol)) return false;
  }
  return true;
}

int LimbChain::jointAtLimit(const LimbVector& qLimb, double tol) const {
  for (int i = 0; i < n_; ++i) {
    if (qLimb[i] <= lower_[i] + tol || qLimb[i] >= upper_[i] - tol) return i;
  }
  return -1;
}

void LimbChain::get(const VecX& q, LimbVector& qLimb) const {
  qLimb.resize(n_);
  for (int i = 0; i < n_; ++i) qLimb[i] = q[limb_->qIndices[static_cast<std::size_t>(i)]];
}

void LimbChain::set(const LimbVector& qLimb, VecX& q) const {
  for (int i = 0; i < n_; ++i) q[limb_->qIndices[static_cast<std::size_t>(i)]] = qLimb[i];
}

Mat3 alignContactRotation(const Mat3& R_WC, const Vec3& n_W) {
  const Vec3 z = R_WC.col(2);
  const Vec3 n = n_W.normalized();
  // Quaternion::setFromTwoVectors handles the antiparallel case (some axis orthogonal to z).
  const Quat q = Quat::FromTwoVectors(z, n);
  return q.toRotationMatrix() * R_WC;
}

namespace {
// Orientation error as a rotation vector in world: R_err = R_target R^T.
Vec3 rotationError(const Mat3& target, const Mat3& R) { return logSO3(target * R.transpose()); }
}  // namespace

bool solveIk(LimbChain& chain, const IkTarget& target, const IkParameters& p, LimbVector& qLimb, IkResult& result) {
  const int n = chain.size();
  chain.clamp(qLimb);
  LimbJacobian J;
  LimbVector dq(n);
  const bool pose = target.kind == IkTarget::Kind::Pose;
  const double lambda2 = p.damping * p.damping;
  result = IkResult();
  double bestErr = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int it = 0;; ++it) {
    chain.update(qLimb);
    const Vec3 ep = target.position - chain.X_WC().translation();
    Vec3 er = Vec3::Zero();
    if (pose) er = rotationError(target.rotation, chain.X_WC().linear());
    result.positionError = ep.norm();
    result.angleError = er.norm();
    result.iterations = it;
    if (result.positionError <= p.positionTolerance && result.angleError <= p.angleTolerance) {
      result.converged = true;
      return true;
    }
    if (it >= p.maxIterations) return false;
    // Stalled (typically pressed against a joint limit): give up early rather than iterate to
    // the bound; the error is a weighted sum so position and angle stalls count alike.
    const double err = result.positionError / p.positionTolerance + result.angleError / p.angleTolerance;
    if (err < bestErr * (1.0 - p.stallImprovement)) {
      bestErr = err;
      stalled = 0;
    } else if (++stalled >= p.stallIterations) {
      return false;
    }
    chain.jacobian(J);
    if (pose) {
      Vec6 e;
      e << ep, er;
      Mat6 A = J * J.transpose();
      A.diagonal().array() += lambda2;
      dq.noalias() = J.transpose() * A.ldlt().solve(e);
    } else {
      Mat3 A = J.topRows<3>() * J.topRows<3>().transpose();
      A.diagonal().array() += lambda2;
      dq.noalias() = J.topRows<3>().transpose() * A.ldlt().solve(ep);
    }
    const double m = dq.cwiseAbs().maxCoeff();
    if (m > p.maxStep) dq *= p.maxStep / m;
    qLimb += dq;
    chain.clamp(qLimb);
  }
}

}  // namespace acyclic
