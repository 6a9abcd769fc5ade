#include "core/plan/vertical_motion.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/smooth_step.h"

namespace gaitapp {

namespace {

// Quintic smoothstep 0 -> 1 on [t0, t1] and its rate (zero rate and acceleration at the ends).
void smooth(double t0, double t1, double t, double& s, double& sd) {
  const double T = t1 - t0, x = std::clamp((t - t0) / T, 0.0, 1.0);
  s = quinticStep(x);
  sd = quinticStepRate(x) / T;
}

// Index of the table interval holding tau and the local coordinate in [0, 1].
int interval(double tau, double dt, int n, double& s) {
  const double f = std::clamp(tau / dt, 0.0, static_cast<double>(n));
  int k = std::min(static_cast<int>(f), n - 1);
  s = f - k;
  return k;
}

// Cubic Hermite through (L0, M0) and (L1, M1) on an interval of length dt: value and rate.
void hermite(double L0, double M0, double L1, double M1, double dt, double s, double& L, double& M) {
  const double s2 = s * s, s3 = s2 * s;
  L = (2 * s3 - 3 * s2 + 1) * L0 + (s3 - 2 * s2 + s) * dt * M0 + (-2 * s3 + 3 * s2) * L1 + (s3 - s2) * dt * M1;
  M = ((6 * s2 - 6 * s) * (L0 - L1)) / dt + (3 * s2 - 4 * s + 1) * M0 + (3 * s2 - 2 * s) * M1;
}

}  // namespace

HeightSample quinticJoin(double t0, const HeightSample& a, double t1, const HeightSample& b, double t) {
  const double T = t1 - t0, s = (t - t0) / T;
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // Quintic Hermite basis (value, first and second derivative in s).
  const double h[6] = {1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5,
                       0.5 * (s2 - 3 * s3 + 3 * s4 - s5), 10 * s3 - 15 * s4 + 6 * s5,
                       -4 * s3 + 7 * s4 - 3 * s5, 0.5 * (s3 - 2 * s4 + s5)};
  const double d[6] = {-30 * s2 + 60 * s3 - 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4,
                       0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4), 30 * s2 - 60 * s3 + 30 * s4,
                       -12 * s2 + 28 * s3 - 15 * s4, 0.5 * (3 * s2 - 8 * s3 + 5 * s4)};
  const double e[6] = {-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3,
                       0.5 * (2 - 18 * s + 36 * s2 - 20 * s3), 60 * s - 180 * s2 + 120 * s3,
                       -24 * s + 84 * s2 - 60 * s3, 0.5 * (6 * s - 24 * s2 + 20 * s3)};
  const double c[6] = {a.z, T * a.zd, T * T * a.zdd, b.z, T * b.zd, T * T * b.zdd};
  HeightSample out;
  for (int i = 0; i < 6; ++i) {
    out.z += h[i] * c[i];
    out.zd += d[i] * c[i] / T;
    out.zdd += e[i] * c[i] / (T * T);
  }
  return out;
}

HeightSample VerticalMotion::arcAt(double x, double v, double a) const {
  // z = H - R + S, S = sqrt(R^2 - u^2), u = x - apex; differentiated twice in time.
  const double R = prof_.radius, u = x - prof_.apex, S = std::sqrt(R * R - u * u);
  HeightSample h;
  h.z = H_ - R + S;
  h.zd = -u * v / S;
  h.zdd = -(v * v + u * a) / S - u * u * v * v / (S * S * S);
  return h;
}

HeightSample VerticalMotion::height(double tau, double x, double v, double a) const {
  const double H = H_;
  HeightSample h;
  switch (prof_.kind) {
    case VerticalProfile::Kind::kConstant:
      h.z = H;
      break;
    case VerticalProfile::Kind::kCosine: {
      const double w = 2 * M_PI / half_, ph = w * (tau - 0.5 * tOic_), A = prof_.amplitude;
      h.z = H + A * std::cos(ph);
      h.zd = -A * w * std::sin(ph);
      h.zdd = -A * w * w * std::cos(ph);
      break;
    }
    case VerticalProfile::Kind::kArc:
      h = tau < tOic_ ? arcAt(x, v, a) : quinticJoin(tOic_, oic_, half_, to_, tau);
      break;
    case VerticalProfile::Kind::kTable:
      h = prof_.table->at(tau, half_);
      break;
  }
  return h;
}

VerticalMotion::VerticalMotion(const EipmPlan& plan, const VerticalProfile& profile, int n)
    : H_(plan.params.height), prof_(profile), tOic_(plan.events[2]), half_(plan.events[4]) {
  const EipmParams& p = plan.params;
  GAITAPP_DEMAND(prof_.kind != VerticalProfile::Kind::kTable || prof_.table, "a table height profile needs its table");
  if (prof_.kind == VerticalProfile::Kind::kArc) {
    // The arc must reach every COG position of single support and the next OTO.
    const double reach = std::max(std::abs(plan.xEvents[0] - prof_.apex), std::abs(plan.xEvents[2] - prof_.apex));
    if (!(prof_.radius > reach))
      throw InputError(SourceLoc{"", 0, "eipm.vertical_radius"},
                       "vertical_radius " + std::to_string(prof_.radius) +
                           " m is shorter than the COG's distance from the arc's apex (" + std::to_string(reach) + " m)");
    oic_ = arcAt(plan.xEvents[2], plan.vEvents[2], plan.aEvents[2]);
    to_ = arcAt(plan.xEvents[4] - p.stepLength, plan.vEvents[4], plan.aEvents[4]);
  }
  // Nodes: each of the four sagittal stages uniformly, so that every event where the moment
  // has a kink or (frontal) a jump is a node. Each node keeps the rate leaving it to the right
  // (Mr) and arriving from the left (Ml).
  first_ = {0, 0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) {
    const double T = plan.events[i + 1] - plan.events[i];
    first_[i + 1] = first_[i] + std::max(2, static_cast<int>(std::lround(n * T / half_)));
  }
  n = first_[4];
  const int nodes = n + 1;
  tau_.assign(nodes, 0.0);
  for (int i = 0; i < 4; ++i) {
    const double t0 = plan.events[i], t1 = plan.events[i + 1];
    const int m = first_[i + 1] - first_[i];
    for (int k = 0; k <= m; ++k) tau_[first_[i] + k] = k == m ? t1 : t0 + (t1 - t0) * k / m;
  }
  // Moments of the ground force at the planned ZMP about the COG (right-stance half, EIPM world).
  auto moment = [&](double tau, double& my, double& mx) {
    const EipmSample s = sampleEipm(plan, std::clamp(tau, 0.0, half_ * (1 - 1e-12)));
    const HeightSample h = height(tau, s.cog.x(), s.cogVel.x(), s.cogAcc.x());
    my = p.mass * ((p.gravity + h.zdd) * (s.cog.x() - s.zmp.x()) - h.z * s.cogAcc.x());
    // Frontal: the EIPM's rate, unless under this height it would put the ZMP farther than
    // the limit from the stance foot's line in single support; then the ZMP sits at the limit.
    mx = s.angMomRate.x();
    if (s.support != EipmSupport::kDouble) {
      const double zmp = s.cog.y() + (mx / p.mass - h.z * s.cogAcc.y()) / (p.gravity + h.zdd);
      const double lim = prof_.zmpLateralLimit, c = std::clamp(zmp, s.zmp.y() - lim, s.zmp.y() + lim);
      if (c != zmp) mx = p.mass * ((p.gravity + h.zdd) * (c - s.cog.y()) + h.z * s.cogAcc.y());
    }
  };
  Ly_.assign(nodes, 0.0);
  Lx_.assign(nodes, 0.0);
  Myr_.assign(nodes, 0.0);
  Myl_.assign(nodes, 0.0);
  Mxr_.assign(nodes, 0.0);
  Mxl_.assign(nodes, 0.0);
  const double eps = 1e-10;
  for (int k = 0; k < nodes; ++k) {
    moment(tau_[k] + eps, Myr_[k], Mxr_[k]);
    moment(tau_[k] - eps, Myl_[k], Mxl_[k]);
  }
  // Simpson's rule per interval (the cubic Hermite through the node rates then has the
  // midpoint rate exactly).
  for (int k = 0; k < n; ++k) {
    double my, mx;
    moment(0.5 * (tau_[k] + tau_[k + 1]), my, mx);
    const double dt = tau_[k + 1] - tau_[k];
    Ly_[k + 1] = Ly_[k] + dt / 6 * (Myr_[k] + 4 * my + Myl_[k + 1]);
    Lx_[k + 1] = Lx_[k] + dt / 6 * (Mxr_[k] + 4 * mx + Mxl_[k + 1]);
  }
  // Sagittal periodicity: remove the net angular impulse in double support, where the ZMP
  // may move between the feet.
  imbalance_ = Ly_[n];
  for (int k = 0; k < nodes; ++k) {
    double b, bd;
    smooth(tOic_, half_, tau_[k], b, bd);
    Ly_[k] -= imbalance_ * b;
    Myr_[k] -= imbalance_ * bd;
    Myl_[k] -= imbalance_ * bd;
  }
  // Constants: sagittal zero-mean over the half cycle (as the EIPM; the whole-body stage
  // chooses its own), frontal L_x(T_half) = -L_x(0) (the left half mirrors the right).
  // The mean of the Hermite interpolant over an interval is (L0 + L1)/2 + dt (M0 - M1)/12.
  double mean = 0;
  for (int k = 0; k < n; ++k) {
    const double dt = tau_[k + 1] - tau_[k];
    mean += dt * (0.5 * (Ly_[k] + Ly_[k + 1]) + dt * (Myr_[k] - Myl_[k + 1]) / 12) / half_;
  }
  const double c = -0.5 * Lx_[n];
  for (int k = 0; k < nodes; ++k) {
    Ly_[k] -= mean;
    Lx_[k] += c;
  }
}

void VerticalMotion::momentum(double tau, int half, Eigen::Vector3d& L, Eigen::Vector3d& Ldot) const {
  tau = std::clamp(tau, 0.0, half_);
  int i = 0;
  while (i < 3 && tau >= tau_[first_[i + 1]]) ++i;
  const int m = first_[i + 1] - first_[i];
  const double t0 = tau_[first_[i]], dt = (tau_[first_[i + 1]] - t0) / m;
  double s;
  const int k = first_[i] + interval(tau - t0, dt, m, s);
  double ly, my, lx, mx;
  hermite(Ly_[k], Myr_[k], Ly_[k + 1], Myl_[k + 1], dt, s, ly, my);
  hermite(Lx_[k], Mxr_[k], Lx_[k + 1], Mxl_[k + 1], dt, s, lx, mx);
  const double sign = half ? -1.0 : 1.0;
  L = Eigen::Vector3d(sign * lx, ly, 0);
  Ldot = Eigen::Vector3d(sign * mx, my, 0);
}

}  // namespace gaitapp
