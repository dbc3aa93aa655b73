#pragma once
// Closed-form and bracketed solutions of the one-dimensional speed conditions of the
// high-speed cap (bounds_estimator.hpp). v >= 0 is a path speed u' [u/s].

#include <algorithm>
#include <cmath>

namespace tss::scaling {

// The largest v in [0, ceiling] such that c2 v^2 + c1 v <= budget on all of [0, v]: the
// smallest positive root of c2 v^2 + c1 v - budget, or ceiling if there is none below it.
// Requires budget >= 0 (the condition holds at rest) and ceiling >= 0.
// (Inline, as is the cubic's first test: a cap tries 8 conditions a joint, most of which do not
// bind, and a call spills every value the cap holds in registers.)
inline double speed_limit_quadratic(double c2, double c1, double budget, double ceiling) {
  // (Where even the positive terms at the ceiling stay within the budget, nothing binds.)
  if ((std::max(c2, 0.0) * ceiling + std::max(c1, 0.0)) * ceiling <= budget) return ceiling;
  // (Without the linear term, the closed form the models without a separate damping were
  // always given, bit for bit.)
  if (c1 == 0) return c2 > 0 ? std::min(ceiling, std::sqrt(budget / c2)) : ceiling;
  // The smaller positive root 2 budget / (c1 + sqrt(c1^2 + 4 c2 budget)), written without
  // cancellation; none where the discriminant is negative or the root is not positive.
  const double discriminant = c1 * c1 + 4 * c2 * budget;
  if (discriminant < 0) return ceiling;
  const double denominator = c1 + std::sqrt(discriminant);
  if (!(denominator > 0)) return ceiling;
  return std::min(ceiling, 2 * budget / denominator);
}

// The largest v in [0, ceiling] such that alpha v^3 + gamma v^2 + beta v <= budget on all of
// [0, v]: the smallest positive root of p(v) = alpha v^3 + gamma v^2 + beta v - budget, or
// ceiling if p stays <= 0 up to it. Requires budget >= 0 and ceiling >= 0. p is split at its
// stationary points into at most three monotone pieces; the root of the first piece where p
// turns positive is bracketed and found by Newton steps safeguarded by bisection (at most 100
// steps, typically fewer than 8). The returned v has p(v) <= 0, so the condition holds there.
// speed_limit_cubic_root: the same past the first test (where the positive terms at the ceiling
// exceed the budget).
double speed_limit_cubic_root(double alpha, double gamma, double beta, double budget, double ceiling);
inline double speed_limit_cubic(double alpha, double gamma, double beta, double budget, double ceiling) {
  // (Where even the positive terms at the ceiling stay within the budget, nothing binds: most
  // conditions of a cap, at the cost of the stationary points and the root otherwise.)
  if (((std::max(alpha, 0.0) * ceiling + std::max(gamma, 0.0)) * ceiling + std::max(beta, 0.0)) * ceiling <= budget) {
    return ceiling;
  }
  return speed_limit_cubic_root(alpha, gamma, beta, budget, ceiling);
}

}  // namespace tss::scaling
