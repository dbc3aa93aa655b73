// One step of the ch.1 filter (docs/filter.md), from rest at 0 towards a step reference at 1:
// far from the reference, the time-optimal filter applies its largest jerk, U+ = 20.
#include <cstdio>

#include "filter/jerk_filter.hpp"

int main() {
  tss::filter::JerkFilter filter(0.001, tss::filter::State{});
  const tss::filter::Bounds bounds{-3, 3, -5, 5, -25, 20};
  const tss::filter::Sample sample = filter.step(tss::filter::Reference{1, 0, 0}, bounds);
  std::printf("x %.17g jerk %.17g\n", sample.state.x, sample.jerk);
  return 0;
}
