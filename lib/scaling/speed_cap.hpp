#pragma once
// Closed-form and bracketed solutions of the one-dimensional speed conditions of the
// high-speed cap (bounds_estimator.hpp). v >= 0 is a path speed u' [u/s].

namespace tss::scaling {

// The largest v in [0, ceiling] such that c2 v^2 + c1 v <= budget on all of [0, v]: the
// smallest positive root of c2 v^2 + c1 v - budget, or ceiling if there is none below it.
// Requires budget >= 0 (the condition holds at rest) and ceiling >= 0.
double speed_limit_quadratic(double c2, double c1, double budget, double ceiling);

// The largest v in [0, ceiling] such that alpha v^3 + gamma v^2 + beta v <= budget on all of
// [0, v]: the smallest positive root of p(v) = alpha v^3 + gamma v^2 + beta v - budget, or
// ceiling if p stays <= 0 up to it. Requires budget >= 0 and ceiling >= 0. p is split at its
// stationary points into at most three monotone pieces; the root of the first piece where p
// turns positive is bracketed and found by Newton steps safeguarded by bisection (at most 100
// steps, typically fewer than 8). The returned v has p(v) <= 0, so the condition holds there.
double speed_limit_cubic(double alpha, double gamma, double beta, double budget, double ceiling);

}  // namespace tss::scaling
