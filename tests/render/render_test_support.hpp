#pragma once
// Shared helpers for the render tests: the test arm model and image statistics.

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "mujoco_model/mujoco_ptr.hpp"
#include "render/image.hpp"

namespace tss::render::testing {

using mujoco_model::DataPtr;
using mujoco_model::ModelPtr;

inline ModelPtr load_test_arm() { return mujoco_model::load_model(TSS_RENDER_TEST_MODEL); }

// Variance of the grey level over all pixels (0 for a blank image).
inline double grey_variance(const Image& image) {
  double sum = 0.0;
  double sum_sq = 0.0;
  const std::size_t n = image.size_bytes() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = (image.data()[3 * i] + image.data()[3 * i + 1] + image.data()[3 * i + 2]) / 3.0;
    sum += g;
    sum_sq += g * g;
  }
  const double mean = sum / static_cast<double>(n);
  return sum_sq / static_cast<double>(n) - mean * mean;
}

}  // namespace tss::render::testing
