#include "scaling/speed_cap.hpp"

#include <algorithm>
#include <cmath>

namespace tss::scaling {

double speed_limit_cubic_root(double alpha, double gamma, double beta, double budget, double ceiling) {
  const auto p = [&](double v) { return ((alpha * v + gamma) * v + beta) * v - budget; };
  const auto dp = [&](double v) { return (3 * alpha * v + 2 * gamma) * v + beta; };
  // Stationary points of p in (0, ceiling), ascending.
  double ends[3] = {ceiling, ceiling, ceiling};
  if (gamma == 0) {  // (as before the quadratic term, bit for bit)
    if (alpha != 0 && -beta / alpha > 0) ends[0] = std::min(ceiling, std::sqrt(-beta / (3 * alpha)));
  } else if (alpha == 0) {
    if (-beta / gamma > 0) ends[0] = std::min(ceiling, -beta / (2 * gamma));
  } else {
    const double discriminant = gamma * gamma - 3 * alpha * beta;
    if (discriminant >= 0) {
      const double q = -(gamma + std::copysign(std::sqrt(discriminant), gamma));  // 3 alpha v1 v2 = beta
      double roots[2] = {q / (3 * alpha), beta / q};
      if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
      int n = 0;
      for (const double r : roots) {
        if (r > 0 && r < ceiling) ends[n++] = r;
      }
    }
  }
  double left = 0;
  for (const double right : ends) {
    if (right > left && p(right) > 0) {
      // p(left) <= 0 < p(right) and p is monotone on [left, right]: one root inside.
      double lo = left, hi = right, v = right;
      for (int k = 0; k < 100 && hi - lo > 1e-12 * hi; ++k) {
        const double slope = dp(v);
        double next = slope > 0 ? v - p(v) / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        const double value = p(next);
        if (value > 0) {
          hi = next;
        } else {
          lo = next;
          if (value == 0) break;
        }
        v = next;
      }
      return lo;
    }
    left = std::max(left, right);
  }
  return ceiling;
}

}  // namespace tss::scaling
