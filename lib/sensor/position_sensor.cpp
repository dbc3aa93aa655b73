#include "sensor/position_sensor.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tss::sensor {

double GaussianSource::uniform_open() {
  // 53 random bits, shifted by half a step so that 0 and 1 never occur.
  return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
}

double GaussianSource::next() {
  if (has_cached_) {
    has_cached_ = false;
    return cached_;
  }
  const double radius = std::sqrt(-2 * std::log(uniform_open()));
  const double angle = 2 * std::numbers::pi * uniform_open();
  cached_ = radius * std::sin(angle);
  has_cached_ = true;
  return radius * std::cos(angle);
}

PositionSensor::PositionSensor(const SensorSettings& settings)
    : noise_(settings.seed),
      outlier_probability_(settings.outlier_probability),
      outlier_size_(settings.outlier_size),
      dropout_probability_(settings.dropout_probability),
      faults_(settings.seed ^ 0x9e3779b97f4a7c15ULL) {
  const auto probability = [](double p) { return p >= 0 && p <= 1; };
  if (!probability(outlier_probability_) || !probability(dropout_probability_) || !(outlier_size_ >= 0)) {
    throw std::invalid_argument("sensor: fault probabilities must be in [0, 1] and outlier_size >= 0");
  }
  if (settings.noise_std.size() != settings.quantisation.size()) {
    throw std::invalid_argument("sensor: noise_std and quantisation sizes differ");
  }
  const auto n = static_cast<Eigen::Index>(settings.noise_std.size());
  noise_std_ = Eigen::Map<const Eigen::VectorXd>(settings.noise_std.data(), n);
  quantisation_ = Eigen::Map<const Eigen::VectorXd>(settings.quantisation.data(), n);
  if ((noise_std_.array() < 0).any() || (quantisation_.array() < 0).any()) {
    throw std::invalid_argument("sensor: noise_std and quantisation must be >= 0");
  }
}

void PositionSensor::measure(const Eigen::VectorXd& q, Eigen::VectorXd& measured) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    // One normal draw per joint and sample even when sigma = 0, so that changing one joint's
    // noise leaves the other joints' noise sequences unchanged.
    double value = q[i] + noise_std_[i] * noise_.next();
    if (quantisation_[i] > 0) value = quantisation_[i] * std::round(value / quantisation_[i]);
    if (outlier_probability_ > 0 || dropout_probability_ > 0) {
      // Always two draws per joint when faults are on: each fault's sequence stays fixed.
      const double outlier = std::generate_canonical<double, 53>(faults_);
      const double dropout = std::generate_canonical<double, 53>(faults_);
      if (outlier < outlier_probability_) value += outlier < outlier_probability_ / 2 ? outlier_size_ : -outlier_size_;
      if (dropout < dropout_probability_) value = std::numeric_limits<double>::quiet_NaN();
    }
    measured[i] = value;
  }
}

}  // namespace tss::sensor
