#include "growing_fit.h"

#include <array>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

double kernel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double r = (a - b).norm();
  return r * r * r;
}

Eigen::Vector4d affine(const Eigen::Vector3d& q) { return {1.0, q.x(), q.y(), q.z()}; }

}  // namespace

GrowingFit::GrowingFit(const std::vector<Constraint>& frame, std::size_t most)
    : most_(static_cast<Eigen::Index>(most)) {
  for (const Constraint& c : frame) mean_ += c.position;
  if (!frame.empty()) mean_ /= static_cast<double>(frame.size());
  for (const Constraint& c : frame) scale_ = std::max(scale_, (c.position - mean_).norm());
  if (!(scale_ > 0.0) || !std::isfinite(scale_)) throw NumericalFailure("constraints coincide or are not finite");
}

/// The four anchors: a first constraint, the farthest from it, the farthest from their line and
/// the farthest from their plane: the largest tetrahedron a greedy pick finds, so P_a is as well
/// conditioned as the constraints allow.
std::array<std::size_t, 4> GrowingFit::choose_anchors(const std::vector<Constraint>& first) {
  std::vector<Eigen::Vector3d> q;
  for (const Constraint& c : first) q.push_back((c.position - mean_) / scale_);
  std::array<std::size_t, 4> pick{0, 0, 0, 0};
  auto farthest = [&](auto distance) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < q.size(); ++i)
      if (distance(q[i]) > distance(q[best])) best = i;
    return best;
  };
  pick[1] = farthest([&](const Eigen::Vector3d& x) { return (x - q[pick[0]]).norm(); });
  const Eigen::Vector3d d = (q[pick[1]] - q[pick[0]]).normalized();
  pick[2] = farthest([&](const Eigen::Vector3d& x) { return (x - q[pick[0]]).cross(d).norm(); });
  const Eigen::Vector3d n = d.cross(q[pick[2]] - q[pick[0]]).normalized();
  pick[3] = farthest([&](const Eigen::Vector3d& x) { return std::abs((x - q[pick[0]]).dot(n)); });
  if (!n.allFinite() || !(std::abs((q[pick[3]] - q[pick[0]]).dot(n)) > 1e-9))
    throw NumericalFailure(
        "the constraints lie in one plane (or on a line): the thin-plate system is singular; "
        "inflation needs points off the drawing plane");
  Eigen::Matrix4d p_a;
  for (int k = 0; k < 4; ++k) p_a.row(k) = affine(q[pick[k]]).transpose();
  p_a_inverse_ = p_a.inverse();
  for (int k = 0; k < 4; ++k) anchors_.push_back({first[pick[k]], q[pick[k]], Eigen::Vector4d::Unit(k)});
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a_aa_(i, j) = kernel(anchors_[static_cast<std::size_t>(i)].q, anchors_[static_cast<std::size_t>(j)].q);
  return pick;
}

GrowingFit::Point GrowingFit::point(const Constraint& c) const {
  Point p{c, (c.position - mean_) / scale_};
  p.w = p_a_inverse_.transpose() * affine(p.q);
  for (int k = 0; k < 4; ++k) p.phi_a(k) = kernel(anchors_[static_cast<std::size_t>(k)].q, p.q);
  p.u = a_aa_ * p.w;
  return p;
}

/// (Z^T A Z)_ij for two non-anchor constraints.
double GrowingFit::reduced(const Point& i, const Point& j) const {
  return kernel(i.q, j.q) - i.w.dot(j.phi_a) - j.w.dot(i.phi_a) + i.w.dot(j.u);
}

void GrowingFit::add(const std::vector<Constraint>& added) {
  std::vector<bool> anchor(added.size(), false);
  if (anchors_.empty()) {
    if (added.size() < 5)
      throw NumericalFailure("a variational implicit surface needs at least 5 constraints, got " +
                             std::to_string(added.size()));
    for (std::size_t i : choose_anchors(added)) anchor[i] = true;
  }
  const std::size_t before = rest_.size();
  for (std::size_t i = 0; i < added.size(); ++i)
    if (!anchor[i]) rest_.push_back(point(added[i]));
  if (rest_.size() > before) grow(rest_.size() - before);
}

/// Extends the Cholesky factor L of the reduced matrix by the last k constraints: with B the new
/// columns against the old constraints and C among the new, the new rows are (L^{-1} B)^T and the
/// new diagonal block the factor of C - B^T L^{-T} L^{-1} B.
void GrowingFit::grow(std::size_t k) {
  const Eigen::Index n = static_cast<Eigen::Index>(rest_.size()), kk = static_cast<Eigen::Index>(k), m = n - kk;
  if (l_.rows() < n) {  // room for the next rounds too: a copy now and then, not every round
    const Eigen::Index room = std::max(n, std::min(2 * std::max(n, l_.rows()), most_));
    Eigen::MatrixXd bigger(room, room);
    bigger.topLeftCorner(m, m) = l_.topLeftCorner(m, m);
    l_.swap(bigger);
  }
  Eigen::MatrixXd b(m, kk), c(kk, kk);
  for (Eigen::Index j = 0; j < kk; ++j) {
    const Point& pj = rest_[static_cast<std::size_t>(m + j)];
    for (Eigen::Index i = 0; i < m; ++i) b(i, j) = reduced(rest_[static_cast<std::size_t>(i)], pj);
    for (Eigen::Index i = j; i < kk; ++i) c(i, j) = reduced(rest_[static_cast<std::size_t>(m + i)], pj);
  }
  if (m > 0) {
    l_.topLeftCorner(m, m).triangularView<Eigen::Lower>().solveInPlace(b);
    l_.block(m, 0, kk, m) = b.transpose();
    c.selfadjointView<Eigen::Lower>().rankUpdate(b.transpose(), -1.0);
  }
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(c);
  if (llt.info() != Eigen::Success) {
    rest_.resize(static_cast<std::size_t>(m));
    throw NumericalFailure(
        "the thin-plate system is not positive definite on the constraint space (coincident constraints?)");
  }
  l_.block(m, m, kk, kk) = c.triangularView<Eigen::Lower>();
}

VariationalImplicit GrowingFit::surface() const {
  const Eigen::Index m = static_cast<Eigen::Index>(rest_.size());
  Eigen::Vector4d f_a;
  for (int k = 0; k < 4; ++k) f_a(k) = anchors_[static_cast<std::size_t>(k)].c.value;
  Eigen::VectorXd y(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Point& p = rest_[static_cast<std::size_t>(i)];
    y(i) = p.c.value - p.w.dot(f_a);  // Z^T f
  }
  const auto l = l_.topLeftCorner(m, m).triangularView<Eigen::Lower>();
  l.solveInPlace(y);
  l.transpose().solveInPlace(y);
  Eigen::Vector4d lambda_a = Eigen::Vector4d::Zero(), a_lambda = Eigen::Vector4d::Zero();
  for (Eigen::Index i = 0; i < m; ++i) {
    lambda_a -= y(i) * rest_[static_cast<std::size_t>(i)].w;
    a_lambda += y(i) * rest_[static_cast<std::size_t>(i)].phi_a;
  }
  a_lambda += a_aa_ * lambda_a;
  const Eigen::Vector4d c = p_a_inverse_ * (f_a - a_lambda);  // the anchors' rows of A lambda + P c = f
  if (!y.allFinite() || !c.allFinite()) throw NumericalFailure("the thin-plate solve produced non-finite weights");
  // Back to world coordinates, as VariationalImplicit::fit does.
  const double s3 = scale_ * scale_ * scale_;
  std::vector<Constraint> centres;
  std::vector<double> weights;
  for (int k = 0; k < 4; ++k) {
    centres.push_back(anchors_[static_cast<std::size_t>(k)].c);
    weights.push_back(lambda_a(k) / s3);
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    centres.push_back(rest_[static_cast<std::size_t>(i)].c);
    weights.push_back(y(i) / s3);
  }
  const Eigen::Vector3d a = c.tail<3>() / scale_;
  return VariationalImplicit::from_weights(std::move(centres), std::move(weights), a, c(0) - a.dot(mean_));
}

}  // namespace inkshape::core
