#pragma once
// The share of the commanded torque that the IDC's feedback supplies in answer to a force F the
// model of the commanded motion leaves out. With the error e = q_d - q, the IDC closes
// e'' + K_D e' + K_P e = M^-1 F per joint, and its feedback torque M (K_P e + K_D e') is F seen
// through (K_D s + K_P) / (s^2 + K_D s + K_P). F is the joints' Coulomb friction where the
// feedback, not a compensation, supplies it (docs/tss.md#friction-through-the-feedback): a flip
// at a joint reversal reaches the commanded torque over some 30 ms and overshoots (13.5 % of it
// at K_P = 900, K_D = 60). Or it is the plant's lag behind a commanded acceleration that changes
// within the period while the torque is held (docs/tss.md#the-plants-lag). Pure computation,
// exact for an F held over each period.

#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace tss::scaling {

// The IDC's gains per joint, K_P [1/s^2] and K_D [1/s].
struct FeedbackGains {
  Eigen::VectorXd kp, kd;
};

class FeedbackResponse {
 public:
  FeedbackResponse() = default;  // no joint: active() is false
  // Starts at rest with no F answered. sample_time T [s] > 0; horizon_periods >= 0: how far
  // on its lowest and highest values can be looked for.
  FeedbackResponse(const FeedbackGains& gains, double sample_time, int horizon_periods);

  bool active() const { return !joints_.empty(); }

  // The feedback's share of the commanded torque [N m] and its rate [N m/s]; with F held from
  // then on, its lowest and highest over that and the next `periods` periods [N m].
  struct Share {
    double torque = 0, rate = 0, low = 0, high = 0;
  };
  // Now, with F = `force` [N m] acting on joint i from now on; periods is clamped to the horizon.
  Share now(Eigen::Index i, double force, int periods = 0) const;
  // A period on, after `held` [N m] acted over it, with `force` acting from then on.
  Share next(Eigen::Index i, double held, double force) const;
  // One period on, F = `held` [N m per joint] acting over it.
  void step(const Eigen::VectorXd& held);

 private:
  // Per joint: the state (p, p') of p'' + K_D p' + K_P p = F, output K_P p + K_D p', and its
  // exact transition over a period with F held: x+ = phi x + gamma F; and the output k periods on
  // with F held, y_k = ahead[k] . (p, p', F), k = 1 .. horizon.
  struct Joint {
    double kp = 0, kd = 0;
    double p = 0, dp = 0;
    double phi[2][2] = {{1, 0}, {0, 1}};
    double gamma[2] = {0, 0};
    std::vector<std::array<double, 3>> ahead;
  };
  static Share output(const Joint& j, double p, double dp, double force, int periods);
  // (p, p') a period on with F = held.
  static std::pair<double, double> advanced(const Joint& j, double held);
  std::vector<Joint> joints_;
};

}  // namespace tss::scaling
