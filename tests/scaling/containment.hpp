#pragma once
// (2.11) read off a manipulator trace (docs/tss.md#what-holds-and-what-does-not): the samples
// whose u', u'', u''' lie outside the intervals R, S, U reported with them, and how many of those
// the TSS declared (a recovery after a limit change, or a disturbance faster than the motion).

#include <algorithm>
#include <cstddef>

#include "io/trace.hpp"
#include "scaling/bounds_estimator.hpp"

namespace tss::scaling::test {

struct Containment {
  long outside = 0;     // samples outside by more than the tolerance
  long undeclared = 0;  // of those, neither recovering nor disturbed
  double worst = 0;     // the largest excess [u/s, u/s^2 or u/s^3]
  double first_undeclared_t = -1;  // [s]; -1 when none
};

inline Containment containment(const io::Trace& t, double tolerance = 1e-9) {
  const auto col = [&](const char* name) { return t.column_index(name); };
  const std::size_t du = col("du"), ddu = col("ddu"), dddu = col("dddu"), status = col("bounds_status");
  const std::size_t du_min = col("du_min"), du_max = col("du_max"), ddu_min = col("ddu_min"),
                    ddu_max = col("ddu_max"), dddu_min = col("dddu_min"), dddu_max = col("dddu_max");
  const unsigned declared = static_cast<unsigned>(BoundsStatus::recovering | BoundsStatus::disturbed);
  Containment c;
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    const double over = std::max({t.at(k, du) - t.at(k, du_max), t.at(k, du_min) - t.at(k, du),
                                  t.at(k, ddu) - t.at(k, ddu_max), t.at(k, ddu_min) - t.at(k, ddu),
                                  t.at(k, dddu) - t.at(k, dddu_max), t.at(k, dddu_min) - t.at(k, dddu)});
    c.worst = std::max(c.worst, over);
    if (over <= tolerance) continue;
    ++c.outside;
    if ((static_cast<unsigned>(t.at(k, status)) & declared) != 0) continue;
    if (c.undeclared++ == 0) c.first_undeclared_t = t.at(k, 0);
  }
  return c;
}

}  // namespace tss::scaling::test
