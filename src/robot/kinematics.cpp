#include "acyclic/robot/kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "acyclic/core/se3.hpp"

namespace acyclic {

RobotData::RobotData(const RobotModel& model)
    : X_WJ(model.njoints(), Iso3::Identity()),
      X_WF(model.nframes(), Iso3::Identity()),
      comW(model.njoints(), Vec3::Zero()),
      subtreeMass(model.njoints(), 0.0),
      subtreeMc(model.njoints(), Vec3::Zero()) {}

namespace {
inline Quat rootQuat(const VecX& q) {
  Quat r(q[6], q[3], q[4], q[5]);
  const double n = r.norm();
  if (n > 0)
    r.coeffs() /= n;
  else
    r = Quat::Identity();
  return r;
}
}  // namespace

Iso3 rootPlacement(const RobotModel& model, const VecX& q) {
  if (!model.hasFloatingBase()) return Iso3::Identity();
  Iso3 X = Iso3::Identity();
  X.linear() = rootQuat(q).toRotationMatrix();
  X.translation() = q.head<3>();
  return X;
}

void setRootPlacement(const RobotModel& model, VecX& q, const Iso3& X_WR) {
  if (!model.hasFloatingBase()) return;
  q.head<3>() = X_WR.translation();
  const Quat r(X_WR.linear());
  q.segment<4>(3) = xyzwFromQuat(r.normalized());
}

void forwardKinematics(const RobotModel& model, RobotData& data, const VecX& q) {
  const auto& joints = model.joints();
  if (model.hasFloatingBase()) {
    Iso3& X = data.X_WJ[0];
    X.setIdentity();
    X.linear() = rootQuat(q).toRotationMatrix();
    X.translation() = q.head<3>();
  } else {
    data.X_WJ[0].setIdentity();
  }
  const int n = model.njoints();
  for (int j = 1; j < n; ++j) {
    const Joint& J = joints[j];
    const double qj = q[J.idxQ];
    Iso3 M = Iso3::Identity();
    if (J.type == JointType::Prismatic)
      M.translation() = qj * J.axis;
    else
      M.linear() = Eigen::AngleAxisd(qj, J.axis).toRotationMatrix();
    data.X_WJ[j] = data.X_WJ[J.parent] * J.X_PJ * M;
  }
  const auto& frames = model.frames();
  const int nf = model.nframes();
  for (int f = 0; f < nf; ++f) data.X_WF[f] = data.X_WJ[frames[f].joint] * frames[f].X_JF;
}

void frameJacobian(const RobotModel& model, const RobotData& data, int frame, Mat6X& J, const Vec3& offset) {
  J.setZero(6, model.nv());
  const auto& joints = model.joints();
  const Vec3 p = data.X_WF[frame] * offset;
  int j = model.frame(frame).joint;
  while (j > 0) {
    const Joint& Jt = joints[j];
    const Vec3 a = data.X_WJ[j].linear() * Jt.axis;
    if (Jt.type == JointType::Prismatic) {
      J.block<3, 1>(0, Jt.idxV) = a;
    } else {
      J.block<3, 1>(0, Jt.idxV) = a.cross(p - data.X_WJ[j].translation());
      J.block<3, 1>(3, Jt.idxV) = a;
    }
    j = Jt.parent;
  }
  if (model.hasFloatingBase()) {
    J.block<3, 3>(0, 0).setIdentity();
    J.block<3, 3>(0, 3) = -hat(p - data.X_WJ[0].translation());
    J.block<3, 3>(3, 3).setIdentity();
  }
}

Vec3 centerOfMass(const RobotModel& model, RobotData& data) {
  const auto& joints = model.joints();
  const int n = model.njoints();
  for (int j = 0; j < n; ++j) {
    data.comW[j] = data.X_WJ[j] * joints[j].com;
    data.subtreeMass[j] = joints[j].mass;
    data.subtreeMc[j] = joints[j].mass * data.comW[j];
  }
  for (int j = n - 1; j > 0; --j) {  // depth-first order: parents come before children
    const int p = joints[j].parent;
    data.subtreeMass[p] += data.subtreeMass[j];
    data.subtreeMc[p] += data.subtreeMc[j];
  }
  data.com = data.subtreeMass[0] > 0 ? Vec3(data.subtreeMc[0] / data.subtreeMass[0]) : data.X_WJ[0].translation();
  return data.com;
}

void comJacobian(const RobotModel& model, RobotData& data, Mat3X& Jcom) {
  Jcom.setZero(3, model.nv());
  centerOfMass(model, data);
  const double M = data.subtreeMass[0];
  if (!(M > 0)) return;
  const auto& joints = model.joints();
  const int n = model.njoints();
  for (int j = 1; j < n; ++j) {
    const Joint& Jt = joints[j];
    const Vec3 a = data.X_WJ[j].linear() * Jt.axis;
    if (Jt.type == JointType::Prismatic) {
      Jcom.col(Jt.idxV) = a * (data.subtreeMass[j] / M);
    } else {
      Jcom.col(Jt.idxV) = a.cross(data.subtreeMc[j] - data.subtreeMass[j] * data.X_WJ[j].translation()) / M;
    }
  }
  if (model.hasFloatingBase()) {
    Jcom.block<3, 3>(0, 0).setIdentity();
    Jcom.block<3, 3>(0, 3) = -hat(data.com - data.X_WJ[0].translation());
  }
}

VecX integrate(const RobotModel& model, const VecX& q, const VecX& v, double dt) {
  VecX out = q;
  const int off = model.hasFloatingBase() ? 7 : 0;
  const int offv = model.hasFloatingBase() ? 6 : 0;
  if (model.hasFloatingBase()) {
    out.head<3>() = q.head<3>() + dt * v.head<3>();
    const Mat3 R = expSO3(dt * v.segment<3>(3)) * rootQuat(q).toRotationMatrix();
    out.segment<4>(3) = xyzwFromQuat(Quat(R).normalized());
  }
  const int n = model.nq() - off;
  out.segment(off, n) = q.segment(off, n) + dt * v.segment(offv, n);
  return out;
}

VecX difference(const RobotModel& model, const VecX& q0, const VecX& q1) {
  VecX v(model.nv());
  const int off = model.hasFloatingBase() ? 7 : 0;
  const int offv = model.hasFloatingBase() ? 6 : 0;
  if (model.hasFloatingBase()) {
    v.head<3>() = q1.head<3>() - q0.head<3>();
    const Mat3 R = rootQuat(q1).toRotationMatrix() * rootQuat(q0).toRotationMatrix().transpose();
    v.segment<3>(3) = logSO3(R);
  }
  const int n = model.nq() - off;
  v.segment(offv, n) = q1.segment(off, n) - q0.segment(off, n);
  return v;
}

VecX neutralConfiguration(const RobotModel& model) {
  VecX q = VecX::Zero(model.nq());
  if (model.hasFloatingBase()) q[6] = 1.0;
  for (int j = 1; j < model.njoints(); ++j) {
    const Joint& J = model.joint(j);
    q[J.idxQ] = std::clamp(0.0, J.lower, J.upper);
  }
  return q;
}

VecX randomConfiguration(const RobotModel& model, Rng& rng, const RandomConfigurationOptions& options) {
  VecX q = VecX::Zero(model.nq());
  if (model.hasFloatingBase()) {
    for (int i = 0; i < 3; ++i) q[i] = rng.uniform(options.rootBounds.min()[i], options.rootBounds.max()[i]);
    q.segment<4>(3) = xyzwFromQuat(rng.quaternion());
  }
  for (int j = 1; j < model.njoints(); ++j) {
    const Joint& J = model.joint(j);
    const double lo = std::isfinite(J.lower) ? J.lower : -options.continuousRange;
    const double hi = std::isfinite(J.upper) ? J.upper : options.continuousRange;
    q[J.idxQ] = rng.uniform(lo, hi);
  }
  return q;
}

VecX clampToLimits(const RobotModel& model, const VecX& q) {
  VecX out = q;
  if (model.hasFloatingBase()) out.segment<4>(3) = xyzwFromQuat(rootQuat(q));
  for (int j = 1; j < model.njoints(); ++j) {
    const Joint& J = model.joint(j);
    out[J.idxQ] = std::clamp(q[J.idxQ], J.lower, J.upper);
  }
  return out;
}

bool withinLimits(const RobotModel& model, const VecX& q, double tol) {
  if (q.size() != model.nq()) return false;
  for (int j = 1; j < model.njoints(); ++j) {
    const Joint& J = model.joint(j);
    const double x = q[J.idxQ];
    if (!(x >= J.lower - tol && x <= J.upper + tol)) return false;
  }
  return true;
}

}  // namespace acyclic
