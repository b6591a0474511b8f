#include "inkshape/core/implicit/variational_implicit.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

void store_centres(const std::vector<Constraint>& c, std::vector<double>& x, std::vector<double>& y,
                   std::vector<double>& z) {
  x.resize(c.size());
  y.resize(c.size());
  z.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    x[i] = c[i].position.x();
    y[i] = c[i].position.y();
    z[i] = c[i].position.z();
  }
}

/// The constraints' positions centred on their mean and scaled to unit size (|x|^3 spans many
/// orders of magnitude otherwise), with their values.
struct Conditioned {
  Eigen::MatrixXd q;
  Eigen::VectorXd f;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double scale = 0.0;
};

Conditioned condition(const std::vector<Constraint>& constraints) {
  const Eigen::Index n = static_cast<Eigen::Index>(constraints.size());
  Conditioned out;
  for (const Constraint& c : constraints) out.mean += c.position;
  out.mean /= static_cast<double>(n);
  for (const Constraint& c : constraints) out.scale = std::max(out.scale, (c.position - out.mean).norm());
  if (!(out.scale > 0.0) || !std::isfinite(out.scale)) throw NumericalFailure("constraints coincide or are not finite");
  out.q.resize(n, 3);
  out.f.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    out.q.row(i) = ((constraints[static_cast<std::size_t>(i)].position - out.mean) / out.scale).transpose();
    out.f(i) = constraints[static_cast<std::size_t>(i)].value;
  }
  return out;
}

/// The thin-plate kernel |q_i - q_j|^3 between every two conditioned positions.
Eigen::MatrixXd kernel_matrix(const Eigen::MatrixXd& q) {
  const Eigen::Index n = q.rows();
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    a(j, j) = 0.0;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      const double r = (q.row(i) - q.row(j)).norm();
      a(i, j) = a(j, i) = r * r * r;
    }
  }
  return a;
}

/// The affine block [1 q]; it must have full rank: constraints all in one plane leave the normal
/// direction of the affine term free and the saddle-point matrix singular.
Eigen::MatrixXd affine_block(const Eigen::MatrixXd& q) {
  Eigen::MatrixXd p(q.rows(), 4);
  p.col(0).setOnes();
  p.rightCols(3) = q;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> rank_check(p);
  rank_check.setThreshold(1e-9);
  if (rank_check.rank() < 4)
    throw NumericalFailure(
        "the constraints lie in one plane (or on a line): the thin-plate system is singular; "
        "inflation needs points off the drawing plane");
  return p;
}

/// Solves [A P; P^T 0] [lambda; c] = [f; 0] in the null space of P^T. P = Q [R; 0]. With
/// lambda = Q [0; y] (so P^T lambda = 0), Q^T f = (Q^T A Q) [0; y] + [R c; 0]: the lower rows give
/// (Q2^T A Q2) y = Q2^T f, the upper four R c = Q1^T f - (Q1^T A Q2) y. `a` is overwritten.
void null_space_solve(Eigen::MatrixXd& a, const Eigen::MatrixXd& p, const Eigen::VectorXd& f, Eigen::VectorXd& lambda,
                      Eigen::Vector4d& c) {
  const Eigen::Index n = a.rows();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(p);
  // Q^T A Q in place of A (no n x n copies: at a few thousand centres the copies and their page
  // faults, not the arithmetic, dominated), then an in-place Cholesky of its lower-right block;
  // the upper-right block, which the Cholesky leaves alone, gives c.
  Eigen::MatrixXd& qtaq = a;
  qtaq.applyOnTheLeft(qr.householderQ().transpose());
  qtaq.applyOnTheRight(qr.householderQ());
  Eigen::VectorXd qtf = f;
  qtf.applyOnTheLeft(qr.householderQ().transpose());
  const Eigen::Index m = n - 4;
  auto block = qtaq.bottomRightCorner(m, m);
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(block);
  if (llt.info() != Eigen::Success)
    throw NumericalFailure(
        "the thin-plate system is not positive definite on the constraint space (coincident constraints?)");
  const Eigen::VectorXd y = llt.solve(qtf.tail(m));
  lambda = Eigen::VectorXd::Zero(n);
  lambda.tail(m) = y;
  lambda.applyOnTheLeft(qr.householderQ());
  const Eigen::Vector4d rhs = qtf.head(4) - qtaq.topRightCorner(4, m) * y;
  c = qr.matrixQR().topLeftCorner(4, 4).triangularView<Eigen::Upper>().solve(rhs);
  if (!lambda.allFinite() || !c.allFinite()) throw NumericalFailure("the thin-plate solve produced non-finite weights");
}

}  // namespace

// seed §4.2; conditioning and the null-space solve: docs/implicit_surfaces.md §1.
VariationalImplicit VariationalImplicit::fit(const std::vector<Constraint>& constraints) {
  const Eigen::Index n = static_cast<Eigen::Index>(constraints.size());
  if (n < 5)
    throw NumericalFailure("a variational implicit surface needs at least 5 constraints, got " + std::to_string(n));
  const Conditioned k = condition(constraints);
  const Eigen::MatrixXd p = affine_block(k.q);
  Eigen::MatrixXd a = kernel_matrix(k.q);
  Eigen::VectorXd lambda;
  Eigen::Vector4d c;
  null_space_solve(a, p, k.f, lambda, c);

  // Back to world coordinates: |q - q_j|^3 = |x - c_j|^3 / s^3 and c'.q = (c'/s).x - (c'/s).m.
  VariationalImplicit out;
  out.constraints_ = constraints;
  store_centres(constraints, out.cx_, out.cy_, out.cz_);
  out.weights_.resize(static_cast<std::size_t>(n));
  const double s3 = k.scale * k.scale * k.scale;
  for (Eigen::Index i = 0; i < n; ++i) out.weights_[static_cast<std::size_t>(i)] = lambda(i) / s3;
  out.a_ = c.tail<3>() / k.scale;
  out.b_ = c(0) - out.a_.dot(k.mean);
  return out;
}

// The field's two hot loops are built twice on x86-64 (GCC function multiversioning), for AVX2 and
// for the baseline, and the loader picks the one the CPU runs: four lanes instead of two, about a
// third off a polygonization. The clones sum in different orders, so two CPUs may differ in the
// last bits; one machine always gives the same result. Clang defines __GNUC__ too, but its
// target_clones on out-of-line member functions leaves the resolver's symbol undefined at link
// (clang 14); under clang the loops are built once, for the baseline, which gives the same field.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define INKSHAPE_FIELD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define INKSHAPE_FIELD_CLONES
#endif

INKSHAPE_FIELD_CLONES double VariationalImplicit::value(const Eigen::Vector3d& x) const {
  const double px = x.x(), py = x.y(), pz = x.z();
  const std::size_t n = weights_.size();
  const double* cx = cx_.data();
  const double* cy = cy_.data();
  const double* cz = cz_.data();
  const double* w = weights_.data();
  double sum = 0.0;
  // The hot loop of polygonizing (docs/implicit_surfaces.md §5): vectorized (the reduction order may change,
  // which moves the result by rounding only).
#pragma omp simd reduction(+ : sum)
  for (std::size_t j = 0; j < n; ++j) {
    const double dx = px - cx[j], dy = py - cy[j], dz = pz - cz[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    sum += w[j] * r2 * std::sqrt(r2);
  }
  return sum + a_.dot(x) + b_;
}

INKSHAPE_FIELD_CLONES double VariationalImplicit::value_and_gradient(const Eigen::Vector3d& x,
                                                                     Eigen::Vector3d& gradient) const {
  const double px = x.x(), py = x.y(), pz = x.z();
  const std::size_t n = weights_.size();
  double sum = 0.0, gx = 0.0, gy = 0.0, gz = 0.0;
  const double* cx = cx_.data();
  const double* cy = cy_.data();
  const double* cz = cz_.data();
  const double* w = weights_.data();
#pragma omp simd reduction(+ : sum, gx, gy, gz)
  for (std::size_t j = 0; j < n; ++j) {
    const double dx = px - cx[j], dy = py - cy[j], dz = pz - cz[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double r = std::sqrt(r2);
    const double wr = w[j] * r;
    sum += wr * r2;
    // d/dx |x - c|^3 = 3 |x - c| (x - c)
    gx += 3.0 * wr * dx;
    gy += 3.0 * wr * dy;
    gz += 3.0 * wr * dz;
  }
  gradient = Eigen::Vector3d(gx, gy, gz) + a_;
  return sum + a_.dot(x) + b_;
}

Eigen::Vector3d VariationalImplicit::gradient(const Eigen::Vector3d& x) const {
  Eigen::Vector3d g;
  value_and_gradient(x, g);
  return g;
}

VariationalImplicit VariationalImplicit::from_weights(std::vector<Constraint> centres, std::vector<double> weights,
                                                      const Eigen::Vector3d& a, double b) {
  VariationalImplicit out;
  out.constraints_ = std::move(centres);
  store_centres(out.constraints_, out.cx_, out.cy_, out.cz_);
  out.weights_ = std::move(weights);
  out.a_ = a;
  out.b_ = b;
  return out;
}

VariationalImplicit VariationalImplicit::translated(const Eigen::Vector3d& k) const {
  VariationalImplicit out = *this;
  for (Constraint& c : out.constraints_) c.position += k;
  store_centres(out.constraints_, out.cx_, out.cy_, out.cz_);
  out.b_ = b_ - a_.dot(k);
  return out;
}

VariationalImplicit VariationalImplicit::rotated(const Eigen::Matrix3d& r) const {
  VariationalImplicit out = *this;
  for (Constraint& c : out.constraints_) c.position = r * c.position;
  store_centres(out.constraints_, out.cx_, out.cy_, out.cz_);
  out.a_ = r * a_;
  return out;
}

VariationalImplicit VariationalImplicit::transformed(const Eigen::Isometry3d& t) const {
  return rotated(t.linear()).translated(t.translation());
}

double VariationalImplicit::max_constraint_residual() const {
  double worst = 0.0;
  for (const Constraint& c : constraints_) worst = std::max(worst, std::abs(value(c.position) - c.value));
  return worst;
}

}  // namespace inkshape::core
