#include "scaling/sliding_extremes.hpp"

#include <stdexcept>

namespace tss::scaling {

SlidingExtremes::SlidingExtremes(Eigen::Index channels, std::size_t window) : window_(window) {
  if (channels <= 0 || window == 0) throw std::invalid_argument("SlidingExtremes: channels and window must be positive");
  const Queue empty{std::vector<std::size_t>(window), std::vector<double>(window), 0, 0};
  lows_.assign(static_cast<std::size_t>(channels), empty);
  highs_.assign(static_cast<std::size_t>(channels), empty);
  low_.setZero(channels);
  high_.setZero(channels);
}

template <class Before>
double SlidingExtremes::push(Queue& q, std::size_t s, double v, Before before) {
  const std::size_t n = window_;
  while (q.count > 0 && !before(q.value[(q.front + q.count - 1) % n], v)) --q.count;
  if (q.count > 0 && q.seq[q.front] + n <= s) {  // the oldest has left the window
    q.front = (q.front + 1) % n;
    --q.count;
  }
  const std::size_t back = (q.front + q.count) % n;
  q.seq[back] = s;
  q.value[back] = v;
  ++q.count;
  return q.value[q.front];
}

void SlidingExtremes::push(const Eigen::VectorXd& values) {
  if (values.size() != low_.size()) throw std::invalid_argument("SlidingExtremes::push: wrong number of channels");
  const std::size_t s = pushed_++;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const auto c = static_cast<std::size_t>(i);
    low_[i] = push(lows_[c], s, values[i], [](double kept, double v) { return kept < v; });
    high_[i] = push(highs_[c], s, values[i], [](double kept, double v) { return kept > v; });
  }
}

}  // namespace tss::scaling
