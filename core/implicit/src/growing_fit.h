#pragma once

// The thin-plate fit of a growing set of constraints, private to core/implicit: centre selection
// (centre_selection.cpp) adds the worst constraints and fits again, round after round.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/implicit/variational_implicit.h"

namespace inkshape::core {

/// The saddle-point system [A P; P^T 0] [lambda; c] = [f; 0] reduced with four anchor constraints
/// (docs/implicit_surfaces.md §2): lambda = Z y, where constraint i's column of Z is its own unit
/// vector with -P_a^{-T} p_i on the anchors, so Z^T P = 0 and Z^T A Z y = Z^T f is positive
/// definite (r^3 is conditionally positive definite of order 2). A constraint's column depends on
/// it and the anchors only: constraints added later add rows and columns to the reduced matrix,
/// and its Cholesky factor grows by a block (O(n^2 k) for k more) instead of being factored
/// again from scratch each round (O(n^3)). The same interpolant as VariationalImplicit::fit, to
/// rounding.
class GrowingFit {
 public:
  /// Conditions positions with the mean and size of `frame` (every candidate, so that the frame
  /// does not move as constraints are added). `most`: the most constraints it will be given (more
  /// are taken too); its room doubles up to that as they come, so a small fit stays small.
  GrowingFit(const std::vector<Constraint>& frame, std::size_t most);
  /// Adds constraints. The first call takes the four anchors from its own (the largest
  /// tetrahedron) and needs at least 5. Throws NumericalFailure as VariationalImplicit::fit does
  /// (too few constraints, all in one plane, coincident ones).
  void add(const std::vector<Constraint>& added);
  /// The function through every constraint added so far, in world coordinates.
  VariationalImplicit surface() const;
  std::size_t size() const { return anchors_.size() + rest_.size(); }

 private:
  struct Point {
    Constraint c;
    Eigen::Vector3d q = Eigen::Vector3d::Zero();      // conditioned position
    Eigen::Vector4d w = Eigen::Vector4d::Zero();      // P_a^{-T} p(q): its weights on the anchors in Z
    Eigen::Vector4d phi_a = Eigen::Vector4d::Zero();  // the kernel to each anchor
    Eigen::Vector4d u = Eigen::Vector4d::Zero();      // A_aa w
  };
  std::array<std::size_t, 4> choose_anchors(const std::vector<Constraint>& first);
  Point point(const Constraint& c) const;
  double reduced(const Point& i, const Point& j) const;
  void grow(std::size_t k);

  Eigen::Vector3d mean_ = Eigen::Vector3d::Zero();
  double scale_ = 0.0;
  std::vector<Point> anchors_, rest_;
  Eigen::Matrix4d a_aa_ = Eigen::Matrix4d::Zero();
  Eigen::Matrix4d p_a_inverse_ = Eigen::Matrix4d::Zero();  // of P_a, rows (1, q) of the anchors
  Eigen::MatrixXd l_;  // the reduced matrix's Cholesky factor, lower, over rest_ (room to grow)
  Eigen::Index most_ = 0;
};

}  // namespace inkshape::core
