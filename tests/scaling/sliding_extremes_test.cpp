// scaling/sliding_extremes.hpp against a scan of the window, on seeded random streams (ties
// included) for windows 1 to 70.

#include "scaling/sliding_extremes.hpp"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace tss::scaling {
namespace {

TEST(SlidingExtremes, EqualToAScanOfTheWindow) {
  std::mt19937 rng(41);
  std::uniform_int_distribution<int> coarse(-5, 5);  // few values: many ties
  std::normal_distribution<double> fine(0, 1);
  for (const std::size_t window : {1u, 2u, 3u, 7u, 60u, 70u}) {
    SlidingExtremes extremes(3, window);
    std::vector<Eigen::VectorXd> stream;
    for (int k = 0; k < 2000; ++k) {
      Eigen::VectorXd v(3);
      v << coarse(rng), fine(rng), k % 100 < 50 ? k : -k;  // ties, noise, runs up and down
      stream.push_back(v);
      extremes.push(v);
      const std::size_t first = stream.size() > window ? stream.size() - window : 0;
      for (Eigen::Index i = 0; i < 3; ++i) {
        double low = stream[first][i], high = low;
        for (std::size_t j = first; j < stream.size(); ++j) {
          low = std::min(low, stream[j][i]);
          high = std::max(high, stream[j][i]);
        }
        ASSERT_EQ(extremes.low()[i], low) << window << " " << k << " " << i;
        ASSERT_EQ(extremes.high()[i], high) << window << " " << k << " " << i;
      }
    }
  }
}

TEST(SlidingExtremes, RejectsAnEmptyWindowAndAWrongSize) {
  EXPECT_THROW(SlidingExtremes(3, 0), std::invalid_argument);
  EXPECT_THROW(SlidingExtremes(0, 5), std::invalid_argument);
  SlidingExtremes extremes(2, 5);
  EXPECT_THROW(extremes.push(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace tss::scaling
