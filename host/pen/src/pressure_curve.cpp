#include "inkshape/host/pen/pressure_curve.h"

#include <algorithm>
#include <cmath>

namespace inkshape::host {

bool PressureCurve::is_linear() const {
  constexpr double e = 1e-12;
  return std::abs(x1 - y1) < e && std::abs(x2 - y2) < e && std::abs(x1 - 1.0 / 3) < e && std::abs(x2 - 2.0 / 3) < e;
}

double PressureCurve::apply(double p) const {
  p = std::clamp(p, 0.0, 1.0);
  if (is_linear()) return p;
  auto bez = [](double t, double a, double b) {
    const double u = 1 - t;
    return 3 * u * u * t * a + 3 * u * t * t * b + t * t * t;
  };
  // x(t) is monotone for control x in [0,1]: bisection finds t with x(t) = p.
  double lo = 0, hi = 1;
  for (int i = 0; i < 40; ++i) {
    const double mid = (lo + hi) / 2;
    (bez(mid, std::clamp(x1, 0.0, 1.0), std::clamp(x2, 0.0, 1.0)) < p ? lo : hi) = mid;
  }
  return std::clamp(bez((lo + hi) / 2, y1, y2), 0.0, 1.0);
}

}  // namespace inkshape::host
