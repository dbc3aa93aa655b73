#pragma once
// An interval on one derivative of u, narrowed by constraints coef x + offset in [lower, upper]
// (the bounds estimator and the speed profile both build theirs this way).

#include <algorithm>

namespace tss::scaling {

struct Interval {
  double lo, hi;
  bool violated = false;  // a constraint with coef = 0 is already outside its limits

  void intersect(double coef, double offset, double lower, double upper) {
    if (coef > 0) {
      lo = std::max(lo, (lower - offset) / coef);
      hi = std::min(hi, (upper - offset) / coef);
    } else if (coef < 0) {
      lo = std::max(lo, (upper - offset) / coef);
      hi = std::min(hi, (lower - offset) / coef);
    } else if (offset < lower || offset > upper) {
      violated = true;
    }
  }

  bool feasible() const { return lo <= hi && !violated; }
};

}  // namespace tss::scaling
