#include "filter/jerk_filter.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "filter/precision.hpp"
#include "filter/stopping.hpp"
#include "filter/velocity_guard.hpp"

namespace tss::filter {

namespace {

template <class F>
using Matrix3T = std::array<std::array<F, 3>, 3>;
using Matrix3 = Matrix3T<double>;

template <class F>
Matrix3T<F> inverse(const Matrix3T<F>& m) {
  const F det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Matrix3T<F> inv{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      // Cofactor of (c, r), transposed.
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      inv[r][c] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
    }
  }
  return inv;
}

bool within(double value, double lower, double upper) {
  const double slack_low = precision::bound_slack_relative * std::max(1.0, std::abs(lower));
  const double slack_high = precision::bound_slack_relative * std::max(1.0, std::abs(upper));
  return value >= lower - slack_low && value <= upper + slack_high;
}

bool within_interval(double value, const JerkInterval& interval) {
  return within(value, interval.lower, interval.upper);
}

bool reference_feasible(const Reference& reference, const Bounds& b) {
  return within(reference.dr, b.dx_min, b.dx_max) && within(reference.ddr, b.ddx_min, b.ddx_max);
}

// Whether the error state is at the rounding floor of the position (see precision.hpp).
// (Nested std::max here and below: the list form is a loop, on the resting path.)
bool on_reference(double e, double de, double dde, const Reference& ref, double T) {
  const double scale =
      std::max(std::max(std::max(1.0, std::abs(ref.r)), std::abs(ref.dr) * T), std::abs(ref.ddr) * T * T);
  const double tolerance = precision::snap_ulps * std::numeric_limits<double>::epsilon() * scale;
  return std::abs(e) <= tolerance && std::abs(de) * T <= tolerance && std::abs(dde) * T * T <= tolerance;
}

// -[A²B AB B]⁻¹ A³ for sample time T, in the arithmetic of F.
template <class F>
Matrix3T<F> dead_beat_gain(F T) {
  // Columns: the effect of u0, u1, u2 on the error state after three samples.
  const Matrix3T<F> reach{{{19 * T * T * T / 6, 7 * T * T * T / 6, T * T * T / 6},
                           {5 * T * T / 2, 3 * T * T / 2, T * T / 2},
                           {T, T, T}}};
  const Matrix3T<F> reach_inverse = inverse(reach);
  const Matrix3T<F> a_cubed{{{1, 3 * T, 9 * T * T / 2}, {0, 1, 3 * T}, {0, 0, 1}}};
  Matrix3T<F> gain{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      F sum = 0;
      for (int k = 0; k < 3; ++k) sum += reach_inverse[r][k] * a_cubed[k][c];
      gain[r][c] = -sum;
    }
  }
  return gain;
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same(const Bounds& a, const Bounds& b) {
  // Every step compares its bounds with the last ones: no library call, no early exit.
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  return ((bits(a.dx_min) ^ bits(b.dx_min)) | (bits(a.dx_max) ^ bits(b.dx_max)) | (bits(a.ddx_min) ^ bits(b.ddx_min)) |
          (bits(a.ddx_max) ^ bits(b.ddx_max)) | (bits(a.dddx_min) ^ bits(b.dddx_min)) |
          (bits(a.dddx_max) ^ bits(b.dddx_max))) == 0;
}

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

}  // namespace

JerkFilter::JerkFilter(double sample_time, const State& initial, Decision decision)
    : T_(sample_time), state_(initial), fast_(decision == Decision::fast) {
  if (!(sample_time > 0) || !std::isfinite(sample_time)) {
    throw std::invalid_argument("JerkFilter: sample_time must be positive and finite");
  }
  half_T2_ = T_ * T_ / 2;
  sixth_T3_ = T_ * T_ * T_ / 6;
  dead_beat_gain_ = dead_beat_gain(T_);
  // The gain's rounding, against the same computation in long double (whose own error is far
  // below the floor of 1e-13 taken here), relative to each column's largest entry.
  const Matrix3T<long double> reference_gain = dead_beat_gain(static_cast<long double>(T_));
  double error = 0;
  for (int c = 0; c < 3; ++c) {
    long double column = 0;
    for (int r = 0; r < 3; ++r) column = std::max(column, std::abs(reference_gain[r][c]));
    for (int r = 0; r < 3; ++r) {
      const long double gap = std::abs(static_cast<long double>(dead_beat_gain_[r][c]) - reference_gain[r][c]);
      if (column > 0) error = std::max(error, static_cast<double>(gap / column));
    }
  }
  gain_error_ = std::max(4 * error, 1e-13);
  for (int c = 0; c < 3; ++c) {
    double column = 0;
    for (int r = 0; r < 3; ++r) column = std::max(column, std::abs(dead_beat_gain_[r][c]));
    gain_column_max_[c] = column * (1 + gain_error_) + std::numeric_limits<double>::min();
  }
  if (!std::isfinite(gain_error_) || !(gain_error_ < 1e-9)) fast_ = false;
}

std::array<double, 3> JerkFilter::dead_beat(double e, double de, double dde) const {
  std::array<double, 3> u{};
  for (int r = 0; r < 3; ++r) {
    u[r] = dead_beat_gain_[r][0] * e + dead_beat_gain_[r][1] * de + dead_beat_gain_[r][2] * dde;
  }
  return u;
}

bool JerkFilter::dead_beat_feasible(const std::array<double, 3>& jerks, const Reference& reference,
                                    const Bounds& b) const {
  State s = state_;
  for (const double u : jerks) {
    if (!within(u, b.dddx_min, b.dddx_max)) return false;
    s = integrate_one(s, u);
    if (!within(s.ddx, b.ddx_min, b.ddx_max) || !within(s.dx, b.dx_min, b.dx_max)) return false;
  }
  // The landing point is the reference three samples on; it must itself be viable.
  const Reference landing = advance(advance(advance(reference, T_), T_), T_);
  return within_interval(0.0, viable_jerk_interval(landing.dr, landing.ddr, b, T_));
}

std::array<double, 2> JerkFilter::four_sample_landing(const Reference& reference,
                                                      const Bounds& b) const {
  // Every quantity along the landing is affine in the first jerk mu: value = p + q mu.
  // Evaluate the landing for mu = 0 and mu = 1 side by side and intersect the intervals.
  double lower = b.dddx_min, upper = b.dddx_max;
  const auto keep_within = [&](double p, double q, double lo, double hi) {
    const double slack_lo = precision::bound_slack_relative * std::max(1.0, std::abs(lo));
    const double slack_hi = precision::bound_slack_relative * std::max(1.0, std::abs(hi));
    lo -= slack_lo;
    hi += slack_hi;
    if (q != 0) {
      const double inverse = 1 / q;
      const double at_lo = (lo - p) * inverse, at_hi = (hi - p) * inverse;
      lower = std::max(lower, std::min(at_lo, at_hi));
      upper = std::min(upper, std::max(at_lo, at_hi));
    } else if (p < lo || p > hi) {
      upper = lower - 1;
    }
  };
  const Reference next_ref = advance(reference, T_);
  State s0 = integrate_one(state_, 0.0);
  State s1 = integrate_one(state_, 1.0);
  const auto jerks0 = dead_beat(s0.x - next_ref.r, s0.dx - next_ref.dr, s0.ddx - next_ref.ddr);
  const auto jerks1 = dead_beat(s1.x - next_ref.r, s1.dx - next_ref.dr, s1.ddx - next_ref.ddr);
  // The jerk bounds first: far from the reference they alone empty the interval.
  for (int i = 0; i < 3; ++i) keep_within(jerks0[i], jerks1[i] - jerks0[i], b.dddx_min, b.dddx_max);
  if (lower > upper) return {lower, upper};
  keep_within(s0.dx, s1.dx - s0.dx, b.dx_min, b.dx_max);
  keep_within(s0.ddx, s1.ddx - s0.ddx, b.ddx_min, b.ddx_max);
  for (int i = 0; i < 2; ++i) {  // the state after the last jerk is the reference itself
    s0 = integrate_one(s0, jerks0[i]);
    s1 = integrate_one(s1, jerks1[i]);
    keep_within(s0.dx, s1.dx - s0.dx, b.dx_min, b.dx_max);
    keep_within(s0.ddx, s1.ddx - s0.ddx, b.ddx_min, b.ddx_max);
  }
  if (lower > upper) return {lower, upper};
  const Reference landing = advance(advance(advance(next_ref, T_), T_), T_);
  if (!within_interval(0.0, viable_jerk_interval(landing.dr, landing.ddr, b, T_))) upper = lower - 1;
  return {lower, upper};
}

const Stop& JerkFilter::cached_stop(double de, double dde, const StopLimits& limits) {
  StopQuery& q = last_stop_;
  const bool same = q.valid && q.de == de && q.dde == dde && q.limits.jerk_up == limits.jerk_up &&
                    q.limits.jerk_down == limits.jerk_down && q.limits.room_up == limits.room_up &&
                    q.limits.room_down == limits.room_down;
  if (!same) {
    Stop stop;
    BoundsMemo& m = bounds_memo_;
    if (fast_ && m.stops > 0) {
      // Made at the second stop under these bounds: bounds that change every sample (the TSS's)
      // would pay for both directions and use one.
      if (m.stops == 1) m.stop = StopConstants(m.bounds.dddx_max, -m.bounds.dddx_min, T_);
      // Riding the braking surface, the last stop was from the state one sample before.
      stop = fastest_stop(de, dde, limits.room_up, limits.room_down, m.stop, q.stop);
    } else {
      stop = fastest_stop(de, dde, limits, T_);
    }
    if (m.stops < 2) ++m.stops;
    // Field by field: a copy of the whole query would read back, in wider moves, values just
    // stored in narrower ones (a stall on every stop).
    q.de = de;
    q.dde = dde;
    q.limits.jerk_up = limits.jerk_up;
    q.limits.jerk_down = limits.jerk_down;
    q.limits.room_up = limits.room_up;
    q.limits.room_down = limits.room_down;
    q.stop.offset = stop.offset;
    q.stop.first_jerk = stop.first_jerk;
    q.stop.samples = stop.samples;
    q.stop.first_phase = stop.first_phase;
    q.stop.hold = stop.hold;
    q.valid = true;
  }
  return q.stop;
}

double JerkFilter::surface_jerk(const Reference& reference, const Bounds& b) {
  const double T = T_;
  const double e = state_.x - reference.r;
  const double de = state_.dx - reference.dr;
  const double dde = state_.ddx - reference.ddr;
  const double room_floor = 1e-9 * (b.ddx_max - b.ddx_min);
  const StopLimits limits{b.dddx_max, -b.dddx_min, std::max(b.ddx_max - reference.ddr, room_floor),
                          std::max(reference.ddr - b.ddx_min, room_floor)};
  const JerkInterval allowed = fast_ ? viable_state_interval(b) : viable_jerk_interval(state_.dx, state_.ddx, b, T);
  const double sigma_tolerance = precision::snap_ulps * std::numeric_limits<double>::epsilon() *
                                 std::max(std::max(1.0, std::abs(reference.r)), std::abs(state_.x));
  const auto sigma_next = [&](double u) {
    const double e1 = e + T * (de + T * (dde / 2 + T * u / 6));
    const double de1 = de + T * (dde + T * u / 2);
    const double dde1 = dde + T * u;
    return e1 + cached_stop(de1, dde1, limits).offset;
  };
  double lo = allowed.lower, hi = allowed.upper;
  double f_lo = 0, f_hi = 0;
  bool have_lo = false, have_hi = false;
  // Decision::fast: sigma_next(u) beyond the tolerance on the side of the hint, told from a bound
  // on the stop's offset instead of the stop (docs/filter.md#fast-path: the computed sum with the
  // bound is at least, or at most, the computed sigma_next). With the stop constants of these
  // bounds (made at their second stop), and not where the next sample would be this one again (at
  // a velocity bound behind a ramp), so that the cruise below is recorded.
  const auto beyond_by_stop_bound = [&](double u, bool below) {
    if (bounds_memo_.stops < 2) return false;
    const double zeroed = std::abs(u) < precision::zero_jerk_relative * (b.dddx_max - b.dddx_min) ? 0 : u;
    if (same(state_.ddx + T * zeroed, state_.ddx) && same(state_.dx + T * state_.ddx + half_T2_ * zeroed, state_.dx) &&
        same(reference.dr + T * reference.ddr, reference.dr)) {
      return false;
    }
    const double e1 = e + T * (de + T * (dde / 2 + T * u / 6));
    const double de1 = de + T * (dde + T * u / 2);
    const double dde1 = dde + T * u;
    const StopConstants& k = bounds_memo_.stop;
    return below ? e1 + stop_offset_upper_bound(de1, dde1, limits.room_up, limits.room_down, k) < -sigma_tolerance
                 : e1 + stop_offset_lower_bound(de1, dde1, limits.room_up, limits.room_down, k) > sigma_tolerance;
  };

  // Off the surface the answer is mostly the full-bound jerk toward it, sample after sample:
  // when the last sample was one, test that end first. A result beyond the tolerance is the
  // answer whatever the current sigma (sigma_next is increasing and equals the current sigma at
  // the stop's own jerk), so this only saves the evaluation of the current stop.
  // (Recorded for the cruise decision: what sigma_next took besides e.)
  if (side_ == SurfaceSide::below) {
    if (fast_ && beyond_by_stop_bound(hi, true)) {
      ++stop_bound_samples_;
      return hi;
    }
    f_hi = sigma_next(hi);
    have_hi = true;
    if (f_hi < -sigma_tolerance) {
      candidate_ = {T * (de + T * (dde / 2 + T * hi / 6)), last_stop_.stop.offset, true};
      return hi;
    }
  } else if (side_ == SurfaceSide::above) {
    if (fast_ && beyond_by_stop_bound(lo, false)) {
      ++stop_bound_samples_;
      return lo;
    }
    f_lo = sigma_next(lo);
    have_lo = true;
    if (f_lo > sigma_tolerance) {
      candidate_ = {T * (de + T * (dde / 2 + T * lo / 6)), last_stop_.stop.offset, true};
      return lo;
    }
  }
  // On the surface (to rounding): the stop's own jerk keeps the next state on it exactly;
  // solving for it instead would turn the rounding of sigma into jerk noise.
  // While riding it, the rounding of the state makes sigma drift (by up to a few rounding
  // units per sample, over the whole stop). Correcting that drift on a hold sample (jerk 0)
  // would flip the jerk sign twice; it is left to the next sample with a nonzero jerk, where
  // the correction only changes the jerk's size (or to the transition sample after the hold).
  // The fields it reads, not a copy of the Stop: the wider moves of a copy would read back the
  // memo's fields just stored (see cached_stop).
  const Stop& stop = cached_stop(de, dde, limits);
  const double sigma = e + stop.offset;
  const double jerk_resolution = precision::zero_jerk_relative * (b.dddx_max - b.dddx_min);
  const bool riding = side_ == SurfaceSide::on && std::abs(stop.first_jerk) <= jerk_resolution &&
                      std::abs(sigma) <= sigma_tolerance * (1 + stop.samples);
  if (riding || std::abs(sigma) <= sigma_tolerance) {
    side_ = SurfaceSide::on;
    return std::clamp(stop.first_jerk, allowed.lower, allowed.upper);
  }
  side_ = sigma < 0 ? SurfaceSide::below : SurfaceSide::above;
  if (sigma < 0) {
    if (!have_hi) f_hi = sigma_next(hi);
    if (f_hi <= 0) return hi;
    if (!have_lo) f_lo = sigma_next(lo);
    if (f_lo >= 0) return lo;
  } else {
    if (!have_lo) f_lo = sigma_next(lo);
    if (f_lo >= 0) return lo;
    if (!have_hi) f_hi = sigma_next(hi);
    if (f_hi <= 0) return hi;
  }
  // Illinois regula falsi on the increasing function sigma_next: bounded iterations.
  const double tolerance = precision::root_relative * (b.dddx_max - b.dddx_min);
  int side = 0;
  double u = lo;
  for (int i = 0; i < precision::max_root_iterations && hi - lo > tolerance; ++i) {
    u = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    u = std::clamp(u, lo, hi);
    const double f = sigma_next(u);
    if (f == 0) return u;
    if (f < 0) {
      lo = u;
      f_lo = f;
      if (side == -1) f_hi /= 2;
      side = -1;
    } else {
      hi = u;
      f_hi = f;
      if (side == 1) f_lo /= 2;
      side = 1;
    }
  }
  return u;
}

JerkInterval JerkFilter::viable_state_interval(const Bounds& b) {
  AccelerationMemo& m = state_acceleration_;
  if (!(m.valid && same(m.part.ddx, state_.ddx))) {
    // Field by field (see cached_stop).
    const ViableAcceleration part = viable_acceleration(state_.ddx, b, T_, bounds_memo_.rise, bounds_memo_.fall);
    m.part.ddx = part.ddx;
    m.part.jerk.lower = part.jerk.lower;
    m.part.jerk.upper = part.jerk.upper;
    m.part.reach_up = part.reach_up;
    m.part.reach_down = part.reach_down;
    m.part.room_up = part.room_up;
    m.part.room_down = part.room_down;
    m.zero_within = false;
    m.certain_low = 0;
    m.certain_high = -1;
    m.valid = true;
  }
  return viable_jerk_interval(state_.dx, m.part, b, T_);
}

void JerkFilter::use_reference_acceleration(double ddr, const Bounds& b) {
  const ViableAcceleration part = viable_acceleration(ddr, b, T_, bounds_memo_.rise, bounds_memo_.fall);
  const double inf = std::numeric_limits<double>::infinity();
  AccelerationMemo& m = reference_acceleration_;  // field by field (see cached_stop)
  m.part = part;
  m.zero_within = within_interval(0.0, part.jerk);
  m.certain_low = inf;
  m.certain_high = -inf;
  m.valid = true;
}

bool JerkFilter::zero_jerk_viable_tested(const Reference& reference, const Bounds& b) {
  AccelerationMemo& m = reference_acceleration_;
  const double dr = reference.dr;
  if (!velocity_bounds_out_of_reach(dr, m.part, b, T_)) {
    return within_interval(0.0, viable_jerk_interval(dr, m.part, b, T_));
  }
  // Where both velocity scales are constant (upper_bound_out_of_reach): [dr, dr], widened to
  // where each side's test holds 64 samples of the parabola on (it moves by T ddr a sample).
  const double region = std::min(std::max(1.0, std::abs(b.dx_max)), std::max(1.0, std::abs(b.dx_min)));
  if (std::abs(dr) <= region) {
    const double ahead = 64 * T_ * std::abs(reference.ddr);
    const double high = dr + ahead, low = dr - ahead;
    m.certain_high = std::abs(high) <= region && upper_bound_out_of_reach(high, m.part, b, T_) ? high : dr;
    m.certain_low = std::abs(low) <= region && lower_bound_out_of_reach(low, m.part, b, T_) ? low : dr;
  }
  return m.zero_within;
}

bool JerkFilter::dead_beat_first_jerk_out(double e, double de, double dde, const BoundsTerms& t) const {
  const double u0 = dead_beat_gain_[0][0] * e + dead_beat_gain_[0][1] * de + dead_beat_gain_[0][2] * dde;
  return !(u0 >= t.jerk_low && u0 <= t.jerk_high);
}

JerkFilter::BoundsTerms JerkFilter::bounds_terms(const Bounds& b) const {
  const double J = std::max(-b.dddx_min, b.dddx_max);
  // The guard (gain_error + 16 eps) S (1 + 2 J) <= J, as a limit on S with a margin for its
  // own rounding; no far test at all for a degenerate jerk bound.
  const double sum_limit = J >= 1e-9 ? J / ((gain_error_ + 16 * kEpsilon) * (1 + 2 * J)) * (1 - 1e-9) : -1;
  return {b.dddx_min - precision::bound_slack_relative * std::max(1.0, std::abs(b.dddx_min)),
          b.dddx_max + precision::bound_slack_relative * std::max(1.0, std::abs(b.dddx_max)),
          std::max(1.0, J), 145.0 / 6 * (T_ * T_ * T_) * J, sum_limit};
}

JerkFilter::FarTerms JerkFilter::far_terms(const Reference& r, double de, double dde, const BoundsTerms& t) const {
  const double T = T_;
  const State& s = state_;
  const double J = t.unit_jerk;
  const double a_dde = std::abs(s.ddx) + std::abs(r.ddr) + T * J;
  const double a_de = std::abs(s.dx) + std::abs(r.dr) + T * (std::abs(s.ddx) + std::abs(r.ddr)) + T * T * J;
  return {T * (4 * de + 8 * T * dde),
          T * (std::abs(s.dx) + std::abs(r.dr)) + T * T * (std::abs(s.ddx) + std::abs(r.ddr)) + T * T * T * J,
          gain_column_max_[1] * a_de + gain_column_max_[2] * a_dde, T * a_de + T * T * a_dde};
}

// Proof. Take the doubles x, r, ... as exact reals, z = (e, de, dde) the exact error state and
// G the exact dead-beat gain. A four-sample landing with first jerk mu (|mu| <= J, the larger
// jerk bound: four_sample_landing starts from [dddx_min, dddx_max]) has the dead-beat jerks
// u1..u3 = G (A z + B mu) of the state it leads to, and lands the position:
//   E4 + T^3/6 (37 mu + 19 u1 + 7 u2 + u3) = 0,  E4 = e + 4 T de + 8 T^2 dde.
// So |E4| > 145/6 T^3 J gives |19 u1 + 7 u2 + u3| > 108 J: some |ui| > 4 J, for every mu.
// four_sample_landing computes ui(mu) as p + q mu from rounded states and the rounded gain;
// with a_e, a_de, a_dde bounding the magnitudes that enter each component (and J' = max(1, J)
// the jerk of the mu = 1 evaluation), S = sum g_j a_j (g: column maxima of the gain, enlarged
// by its relative error), the computed p + q mu is within (gain_error + 16 eps) S (1 + 2 J) of
// ui(mu), which the guard keeps below J: the bad ui is above 3 J computed, where the accepted
// jerks are below 1.01 J; the rounding of the interval's ends (3 eps of |p| / |q|, p <= S) is
// far below the gap 1.99 J / |q| between the two. So every mu is refused by some jerk, the
// interval is empty, and so (each constraint only narrowing it) is four_sample_landing's.
// Three samples: dead_beat_first_jerk_out decides those it skips exactly.
// The rounding of E4 itself (e, de, dde and the sum) is within the 256 eps slack.
bool JerkFilter::too_far_to_land(double e, double x, double r, const FarTerms& terms, const BoundsTerms& t) const {
  const double scale_e = std::abs(x) + std::abs(r) + terms.scale_e_rest;
  if (!(gain_column_max_[0] * scale_e + terms.sum_rest <= t.sum_limit)) return false;
  return std::abs(e + terms.e4_part) > t.far_threshold + 256 * kEpsilon * (scale_e + terms.slack_rest);
}

double JerkFilter::decide_full(const Reference& reference, const Bounds& b) {
  const double e = state_.x - reference.r;
  const double de = state_.dx - reference.dr;
  const double dde = state_.ddx - reference.ddr;
  // Staying on the reference needs jerk 0 to be viable too: a parabola about to cross a
  // velocity bound must be left early enough to brake onto the bound (a step or a ramp within
  // the bounds stays viable).
  const auto zero_jerk_viable = [&] {
    return reference.ddr == 0 ||
           within_interval(0.0, viable_jerk_interval(reference.dr, reference.ddr, b, T_));
  };
  if (reference_feasible(reference, b) && on_reference(e, de, dde, reference, T_) && zero_jerk_viable()) {
    state_ = {reference.r, reference.dr, reference.ddr};
    return 0;
  }
  if (const auto landing = dead_beat(e, de, dde); dead_beat_feasible(landing, reference, b)) {
    return std::clamp(landing[0], b.dddx_min, b.dddx_max);
  }
  if (const auto first = four_sample_landing(reference, b); first[0] <= first[1]) {
    return std::clamp(surface_jerk(reference, b), first[0], first[1]);
  }
  return surface_jerk(reference, b);
}

double JerkFilter::decide_fast(const Reference& reference, const Bounds& b, bool feasible) {
  candidate_.valid = false;
  const double e = state_.x - reference.r;
  const double de = state_.dx - reference.dr;
  const double dde = state_.ddx - reference.ddr;
  const BoundsTerms& t = bounds_memo_.terms;
  if (!dead_beat_first_jerk_out(e, de, dde, t)) {
    if (const auto landing = dead_beat(e, de, dde); dead_beat_feasible(landing, reference, b)) {
      return std::clamp(landing[0], b.dddx_min, b.dddx_max);
    }
  }
  const FarTerms far = far_terms(reference, de, dde, t);
  if (!too_far_to_land(e, state_.x, reference.r, far, t)) {
    if (const auto first = four_sample_landing(reference, b); first[0] <= first[1]) {
      return std::clamp(surface_jerk(reference, b), first[0], first[1]);
    }
  }
  const double jerk = surface_jerk(reference, b);
  if (candidate_.valid) {
    // The full-bound jerk from the side hint: what the next sample needs to take it again.
    // Field by field (see cached_stop).
    Cruise& c = cruise_;
    c.dx = state_.dx;
    c.ddx = state_.ddx;
    c.dr = reference.dr;
    c.ddr = reference.ddr;
    c.de = de;
    c.dde = dde;
    c.u0_de = dead_beat_gain_[0][1] * de;
    c.u0_dde = dead_beat_gain_[0][2] * dde;
    c.far = far;
    c.feasible = feasible;
    c.e1_part = candidate_.e1_part;
    c.offset = candidate_.offset;
    c.jerk = jerk;
    c.below = side_ == SurfaceSide::below;
    c.valid = true;
  }
  return jerk;
}

// With a valid cruise_: exactly what decide_full() does on these inputs when the key matches
// (the bounds are the same, or cruise_ would have been cleared): the reference's feasibility,
// the viable interval (so the jerk), the stop limits and the next state's stop depend only on
// the key; what depends on x and r is evaluated as decide_full() evaluates it.
bool JerkFilter::cruise(const Reference& reference, double& jerk) {
  const Cruise& c = cruise_;
  if (!(same(c.dx, state_.dx) && same(c.ddx, state_.ddx) && same(c.dr, reference.dr) &&
        same(c.ddr, reference.ddr))) {
    return false;
  }
  const double e = state_.x - reference.r;
  if (c.feasible && on_reference(e, c.de, c.dde, reference, T_)) return false;
  const BoundsTerms& t = bounds_memo_.terms;
  const double u0 = dead_beat_gain_[0][0] * e + c.u0_de + c.u0_dde;
  if (u0 >= t.jerk_low && u0 <= t.jerk_high) return false;
  if (!too_far_to_land(e, state_.x, reference.r, c.far, t)) return false;
  const double sigma_tolerance = precision::snap_ulps * std::numeric_limits<double>::epsilon() *
                                 std::max(std::max(1.0, std::abs(reference.r)), std::abs(state_.x));
  const double f = e + c.e1_part + c.offset;
  if (c.below ? !(f < -sigma_tolerance) : !(f > sigma_tolerance)) return false;
  jerk = c.jerk;
  return true;
}

void JerkFilter::use_bounds(const Bounds& b) {
  // within()'s limits, computed as within() computes them.
  const auto slack = [](double bound) { return precision::bound_slack_relative * std::max(1.0, std::abs(bound)); };
  const auto low = [&](double bound) { return bound - slack(bound); };
  const auto high = [&](double bound) { return bound + slack(bound); };
  // Field by field: the stop constants are left to cached_stop.
  BoundsMemo& m = bounds_memo_;
  m.bounds = b;
  m.terms = bounds_terms(b);
  m.stops = 0;
  m.dx_low = low(b.dx_min);
  m.dx_high = high(b.dx_max);
  m.ddx_low = low(b.ddx_min);
  m.ddx_high = high(b.ddx_max);
  m.rise = acceleration_margin(b.dddx_max, T_);
  m.fall = acceleration_margin(-b.dddx_min, T_);
  m.valid = true;
  reference_acceleration_.valid = false;
  state_acceleration_.valid = false;
  cruise_.valid = false;
}

// Inline in step(): most of what resting on a parabola costs.
inline bool JerkFilter::zero_jerk_viable(const Reference& reference, const Bounds& b) {
  if (reference.ddr == 0) return true;  // a step or a ramp within the bounds stays viable
  const AccelerationMemo& m = reference_acceleration_;
  if (!(m.valid && same(m.part.ddx, reference.ddr))) use_reference_acceleration(reference.ddr, b);
  // Within the interval where both velocity bounds were found out of reach (zero_jerk_viable_tested).
  if (reference.dr >= m.certain_low && reference.dr <= m.certain_high) return m.zero_within;
  return zero_jerk_viable_tested(reference, b);
}

Sample JerkFilter::step(const Reference& reference, const Bounds& b) {
  if (!fast_) return finish(decide_full(reference, b), b);
  if (!(bounds_memo_.valid && same(bounds_memo_.bounds, b))) use_bounds(b);
  if (cruise_.valid) {
    double jerk = 0;
    if (cruise(reference, jerk)) {
      // The jerk was zeroed (or not) when the cruise was recorded: the same test on the same
      // jerk and bounds.
      ++cruise_samples_;
      const Sample out{state_, jerk};
      state_ = integrate_one(state_, jerk);
      return out;
    }
    cruise_.valid = false;
  }
  // decide_full()'s first branch: resting on the reference.
  const BoundsMemo& m = bounds_memo_;
  const bool feasible = reference.dr >= m.dx_low && reference.dr <= m.dx_high && reference.ddr >= m.ddx_low &&
                        reference.ddr <= m.ddx_high;
  if (feasible &&
      on_reference(state_.x - reference.r, state_.dx - reference.dr, state_.ddx - reference.ddr, reference, T_) &&
      zero_jerk_viable(reference, b)) {
    state_ = {reference.r, reference.dr, reference.ddr};
    const Sample out{state_, 0.0};
    state_ = integrate_one(state_, 0.0);
    return out;
  }
  return decided_step(reference, b, feasible);
}

Sample JerkFilter::decided_step(const Reference& reference, const Bounds& b, bool feasible) {
  return finish(decide_fast(reference, b, feasible), b);
}

Sample JerkFilter::finish(double jerk, const Bounds& b) {
  if (std::abs(jerk) < precision::zero_jerk_relative * (b.dddx_max - b.dddx_min)) jerk = 0;
  if (cruise_.valid) cruise_.jerk = jerk;  // recorded by decide_fast(): keep it zeroed as output
  const Sample out{state_, jerk};
  state_ = integrate_one(state_, jerk);
  return out;
}

}  // namespace tss::filter
