#pragma once
// [dep] A vertical COG motion on top of the EIPM (docs/eipm.md, "Vertical COG motion"). The
// EIPM keeps the COG at height H; on the bundled model that forces a crouched gait. This adds
// a planned height z(t) and, so that the ground force still acts at the EIPM's ZMP, replaces
// the angular momentum by the one that the varying height implies:
//
//   M_y = m [(g + z'')(x - zmp_x) - z x'']          (sagittal, about the lateral axis)
//   M_x = m [(g + z'')(zmp_y - y) + z y'']          (frontal, about the forward axis)
//
// (the moment of F = m (x'', y'', g + z'') at the ZMP about the COG; with z = H they are the
// EIPM's own). The sagittal M is given a small correction in double support so that it
// integrates to zero over the half cycle (periodic momentum). Frontally the EIPM's momentum is
// kept (with c_y = 1 the ground force still passes through the COG) unless the ZMP it implies
// under the varying height leaves the stance foot by more than a limit; there the ZMP is put
// at the limit and M_x follows. The frontal one needs no periodicity correction (the left
// half mirrors the right). Both are integrated once per plan into a table and
// sampled by cubic Hermite interpolation, without allocation.
#include <array>
#include <memory>
#include <vector>

#include "core/plan/eipm.h"
#include "core/plan/phase_height.h"

namespace gaitapp {

/// Shape of the planned COG height over a half cycle.
struct VerticalProfile {
  enum class Kind {
    kConstant,  // z = H (the paper)
    kCosine,    // z = H + A cos(2 pi (tau - t_mss) / T_half), t_mss = mid single support
    kArc,       // single support: z = H - R + sqrt(R^2 - (x - apex)^2) over the stance
                // ankle (inverted-pendulum vault); double support: quintic join (C2)
    kTable,     // z(tau / T_half) given (PhaseHeight), e.g. measured on the legs by the
                // gait pipeline (docs/eipm.md, "Height from the legs")
  };
  Kind kind = Kind::kConstant;
  double amplitude = 0;  // A (kCosine), m
  double radius = 0;     // R (kArc), m
  double apex = 0;       // COG x over the stance ankle at the top of the arc (kArc), m
  std::shared_ptr<const PhaseHeight> table;  // kTable
  // Frontal: the largest lateral distance of the ZMP from the stance foot's line in single
  // support (0: the ZMP stays on the line; +inf: the EIPM's frontal momentum unchanged), m.
  double zmpLateralLimit = 0.03;
};

/// The vertical motion of one plan: height profile plus the consistent angular momentum.
class VerticalMotion {
 public:
  /// Tabulates the momentum over one half cycle (about n intervals, every event a node). Throws InputError (element
  /// eipm.vertical_radius) when the arc does not reach the COG positions of the plan.
  VerticalMotion(const EipmPlan& plan, const VerticalProfile& profile, int n = 400);

  /// Height at time tau within the half cycle, for the COG at x (rel. stance ankle) moving
  /// with v, a. Valid for any half (the height is the same in both).
  HeightSample height(double tau, double x, double v, double a) const;

  /// Angular momentum about the COG and its rate (EIPM world: x frontal, y sagittal) at time
  /// tau within half cycle `half` (0 right stance, 1 left stance: frontal mirrored).
  void momentum(double tau, int half, Eigen::Vector3d& L, Eigen::Vector3d& Ldot) const;

  /// The sagittal correction: integral of the moment M_y over a half cycle before it was
  /// removed in double support, N m s (0 for the constant profile).
  double sagittalImbalance() const { return imbalance_; }

 private:
  HeightSample arcAt(double x, double v, double a) const;

  double H_ = 0;                          // EIPM height H, m
  VerticalProfile prof_;
  double tOic_ = 0, half_ = 0;          // OIC and the half cycle, s
  HeightSample oic_, to_;                 // arc ends joined in double support
  std::vector<double> tau_;                // n + 1 nodes over [0, T_half], s
  std::array<int, 5> first_{};             // first node of each sagittal stage (and n)
  std::vector<double> Ly_, Lx_;            // momentum at the nodes, kg m^2/s
  std::vector<double> Myr_, Myl_, Mxr_, Mxl_;  // its rate leaving / reaching each node, N m
  double imbalance_ = 0;
};

/// Quintic Hermite on [t0, t1] matching value, rate and acceleration at both ends.
HeightSample quinticJoin(double t0, const HeightSample& a, double t1, const HeightSample& b, double t);

}  // namespace gaitapp
