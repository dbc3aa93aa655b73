#pragma once
// The least and the largest of the last `window` values of a stream, per channel: monotonic
// queues over rings allocated once, O(1) amortised per value (the profile method's trusted
// disturbance over kTrustTime, docs/tss.md#feedback-reserve; a scan of the window cost about 5 %
// of its period).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace tss::scaling {

class SlidingExtremes {
 public:
  SlidingExtremes() = default;
  // window >= 1 values per channel; allocates here only.
  SlidingExtremes(Eigen::Index channels, std::size_t window);
  // Appends one value per channel: the window then holds the last min(window, appended) of them.
  void push(const Eigen::VectorXd& values);
  const Eigen::VectorXd& low() const { return low_; }
  const Eigen::VectorXd& high() const { return high_; }

 private:
  // Sequence numbers and values, oldest first, in a ring of window slots.
  struct Queue {
    std::vector<std::size_t> seq;
    std::vector<double> value;
    std::size_t front = 0, count = 0;
  };
  // Appends (s, v), first dropping the newer entries that v makes useless (before(v, kept): v
  // wins over kept) and then those older than the window; returns the front's value.
  template <class Before>
  double push(Queue& q, std::size_t s, double v, Before before);

  std::size_t window_ = 1, pushed_ = 0;
  std::vector<Queue> lows_, highs_;
  Eigen::VectorXd low_, high_;
};

}  // namespace tss::scaling
