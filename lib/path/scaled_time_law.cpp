#include "path/scaled_time_law.hpp"

#include <cmath>
#include <stdexcept>

namespace tss::path {

ScaledTimeLaw::ScaledTimeLaw(std::shared_ptr<const TimeLaw> base, double slowdown)
    : base_(std::move(base)), slowdown_(slowdown) {
  if (!base_) throw std::invalid_argument("scaled time law: no base law");
  if (!(std::isfinite(slowdown_) && slowdown_ > 0)) {
    throw std::invalid_argument("scaled time law: the slowdown must be finite and positive");
  }
}

ParameterState ScaledTimeLaw::sample(double t) const {
  const double k = slowdown_;
  const ParameterState s = base_->sample(t / k);
  return {s.u, s.du / k, s.ddu / (k * k), s.dddu / (k * k * k)};
}

}  // namespace tss::path
