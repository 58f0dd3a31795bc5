// Fixed-capacity joint-space vectors and matrices. Every plant here has one or two joints,
// so the storage lives on the stack (no allocation in the ODE right-hand side) while the
// size stays dynamic. Works for double, ceres::Jet and Eigen::AutoDiffScalar.
#pragma once

#include <Eigen/Core>

namespace ninatune::models {

inline constexpr int kMaxJoints = 2;

template <typename T>
using JointVector = Eigen::Matrix<T, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;

template <typename T>
using JointMatrix =
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;

}  // namespace ninatune::models
