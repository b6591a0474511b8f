#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace inkshape::core {

/// A point where the implicit function takes a given value: 0 on the surface ("zero point"), 1
/// outside ("plus point"), seed §4.2 after Turk and O'Brien.
struct Constraint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double value = 0.0;
  friend bool operator==(const Constraint&, const Constraint&) = default;
};

/// A variational implicit surface (seed §4.2): the thin-plate function
///   f(x) = sum_j d_j |x - c_j|^3 + a.x + b
/// that interpolates the constraints. f < 0 is inside, f > 0 outside.
class VariationalImplicit {
 public:
  VariationalImplicit() = default;

  /// Fits the function to the constraints (each a centre). The saddle-point system is solved in
  /// coordinates centred and scaled to unit size, on the null space of the affine block with a
  /// Cholesky factorization (r^3 is conditionally positive definite of order 2, so the projected
  /// matrix is positive definite for distinct points). Throws NumericalFailure when the system is
  /// singular: fewer than 4 constraints, all of them in one plane (docs/implicit_surfaces.md §5), or
  /// coincident points.
  static VariationalImplicit fit(const std::vector<Constraint>& constraints);

  /// The function of a fit solved elsewhere (the growing fit of centre selection): its centres,
  /// their weights and the affine part a.x + b, in world coordinates.
  static VariationalImplicit from_weights(std::vector<Constraint> centres, std::vector<double> weights,
                                          const Eigen::Vector3d& a, double b);

  double value(const Eigen::Vector3d& x) const;
  Eigen::Vector3d gradient(const Eigen::Vector3d& x) const;
  /// Value and gradient in one pass.
  double value_and_gradient(const Eigen::Vector3d& x, Eigen::Vector3d& gradient) const;

  /// The same surface moved by `k`: centres move, the weights stay, b becomes b - a.k (seed §4.2).
  VariationalImplicit translated(const Eigen::Vector3d& k) const;
  /// The same surface rotated about the origin: centres rotate, a becomes R a (seed §4.2).
  VariationalImplicit rotated(const Eigen::Matrix3d& r) const;
  /// Rigid motion: rotation then translation.
  VariationalImplicit transformed(const Eigen::Isometry3d& t) const;

  std::size_t centre_count() const { return weights_.size(); }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  /// The largest |f(c_j) - value_j| over the constraints: how well the fit interpolates.
  double max_constraint_residual() const;

  friend bool operator==(const VariationalImplicit&, const VariationalImplicit&) = default;

 private:
  std::vector<Constraint> constraints_;  // the centres, with the values they interpolate
  // Centres as structure of arrays for vectorized evaluation.
  std::vector<double> cx_, cy_, cz_;
  std::vector<double> weights_;
  Eigen::Vector3d a_ = Eigen::Vector3d::Zero();
  double b_ = 0.0;
};

}  // namespace inkshape::core
