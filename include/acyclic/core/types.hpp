#pragma once
/// @file
/// Eigen aliases used across acyclic. Frames follow the `X_AB` convention: the pose of
/// frame B expressed in frame A (so `X_WB` is the placement of B in the world W).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace acyclic {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using VecX = Eigen::VectorXd;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using MatX = Eigen::MatrixXd;
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Quat = Eigen::Quaterniond;
using Iso3 = Eigen::Isometry3d;
using Vec3i = Eigen::Vector3i;

}  // namespace acyclic
