#pragma once
// A time law slowed down uniformly by a factor k: u(t) = base(t / k). Time is stretched about
// t = 0 (the TimeLaw interface has no start time), so a base law that starts at t0 now starts at
// k t0 and ends at k end_time(). Derivatives scale by 1/k, 1/k^2, 1/k^3; the path is the same.

#include <memory>

#include "path/time_law.hpp"

namespace tss::path {

class ScaledTimeLaw final : public TimeLaw {
 public:
  // base not null, slowdown k finite and > 0 (k > 1 slows down); throws std::invalid_argument otherwise.
  ScaledTimeLaw(std::shared_ptr<const TimeLaw> base, double slowdown);
  ParameterState sample(double t) const override;
  double end_time() const override { return slowdown_ * base_->end_time(); }
  double slowdown() const { return slowdown_; }

 private:
  std::shared_ptr<const TimeLaw> base_;
  double slowdown_;
};

}  // namespace tss::path
