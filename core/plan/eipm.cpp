#include "core/plan/eipm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "core/common/error.h"

namespace gaitapp {
namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kStageNames[4] = {"OTO->HR", "HR->OIC", "OIC->MS", "MS->TO"};
const char* const kEventNames[5] = {"OTO", "HR", "OIC", "MS", "TO"};
// The COG counts as stopped below 0.1 % of v_oto: (1e-3)^2 of v_oto^2. Closer to a standstill
// the stage durations diverge and the closed forms lose the angular-momentum periodicity.
constexpr double kStopFractionSq = 1e-6;

// Throws the one-line input error naming the parameter.
[[noreturn]] void fail(const std::string& param, const std::string& msg) {
  throw InputError(SourceLoc{"", 0, "eipm." + param}, msg);
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// The half cycle's periodicity (exact in closed form) lost to rounding: settings of absurd scale.
[[noreturn]] void failScale(const EipmParams& p, const std::string& what) {
  fail("height", "no periodic gait to 1e-9 (sagittal " + what + ") at this scale: H = " + num(p.height) +
                     " m, step_length = " + num(p.stepLength) + " m, pivot_height = " + num(p.pivotHeight) + " m");
}

// The boundary postures of docs/eipm.md 3.1-3.2 (x_MS = zmp_MS = 0 still unknown, a_MS = 0)
// and the single-support part of the velocity-periodicity sum of 3.3,
// K = (x_hr - x_oto)(a_oto + a_hr) + (x_oic - x_hr)(a_hr + a_oic).
struct Postures {
  std::array<double, 5> x{}, z{}, a{};  // COG x, ZMP x (m), acceleration (m/s^2) at the events
  double kv = 0;                        // g / (H + r), 1/s^2
  double known = 0;                     // K, m^2/s^2
};

Postures boundaryPostures(const EipmParams& p) {
  const double L = p.stepLength;
  Postures b;
  b.kv = p.gravity / (p.height + p.pivotHeight);
  // Known postures: ZMP under heel, metatarsals, toe; TO is OTO one step ahead.
  b.x = {p.xOto, p.xHr, p.xOic, 0.0, p.xOto + L};
  b.z = {p.heel, p.metatarsal, p.toe, 0.0, L + p.heel};
  for (int i : {0, 1, 2, 4}) b.a[i] = b.kv * (b.x[i] - b.z[i]);
  b.known = (b.x[1] - b.x[0]) * (b.a[0] + b.a[1]) + (b.x[2] - b.x[1]) * (b.a[1] + b.a[2]);
  return b;
}

// The sagittal feasibility rules (docs/eipm.md 3.5-3.6), stated once: each is a margin that is
// > 0 exactly where the rule holds. eipmMargins hands them to the optimizer as g(p) >= 0, and
// planEipm refuses p at the first rule whose margin is not > 0 (checkSettings, planSagittal).
// The MS margins divide by k_v max(accel_drop, dropFloor) (0: unfloored, for the planner,
// which reads them only after the acceleration rule held).
struct SagittalRules {
  Postures b;
  EipmMargins m;
  double toAfterOic = 0;                 // x_TO - x_OIC, m (implied by the two MS margins)
  double accelDropRate = 0;              // a_OIC - a_TO (= k_v accel_drop), m/s^2
  std::array<double, 4> stageSpeedSq{};  // per stage: smallest v^2 less the standstill threshold, m^2/s^2
  SmoothDoubleSupport smooth;            // the smooth law's shape (p.smoothDoubleSupport), no time table
};

// The acceleration rule: a_OIC - a_TO above this (m/s^2), i.e. accel_drop > 1e-12 / k_v.
constexpr double kMinAccelDropRate = 1e-12;

SagittalRules sagittalRules(const EipmParams& p, double dropFloor) {
  SagittalRules r;
  r.b = boundaryPostures(p);
  const auto& x = r.b.x;
  const auto& a = r.b.a;
  EipmMargins& m = r.m;
  m.hrAfterOto = x[1] - x[0];
  m.oicAfterHr = x[2] - x[1];
  r.toAfterOic = x[4] - x[2];
  r.accelDropRate = a[2] - a[4];
  m.accelDrop = r.accelDropRate / r.b.kv;
  // x_MS - x_OIC = ((x_OIC - x_TO) a_TO - K) / (a_OIC - a_TO), x_TO - x_MS = ((x_TO - x_OIC) a_OIC + K) / (...),
  // with the denominator floored so that both stay finite and keep their sign through a_OIC = a_TO.
  const double den = r.b.kv * std::max(m.accelDrop, dropFloor);
  m.msAfterOic = ((x[2] - x[4]) * a[4] - r.b.known) / den;
  m.msBeforeTo = ((x[4] - x[2]) * a[2] + r.b.known) / den;
  // v^2 along the four stages (trapezoid rule on a linear in x), from v_oto^2, any sign.
  double xs[5] = {x[0], x[1], x[2], x[2] + m.msAfterOic, x[4]};
  const double stopped = kStopFractionSq * p.vOto * p.vOto;
  double w = p.vOto * p.vOto;
  m.minSpeedSq = w;
  // Smooth law (3.8): the ZMP stays between the trailing toe and the leading heel exactly when
  // |lambda| <= 3 D; MS is mid double support. dx floored (1 mm) so that the margins stay
  // finite; x_OIC < x_TO is part of the first. The double support's v^2 is the law's polynomial.
  const bool smooth = p.smoothDoubleSupport;
  if (smooth) {
    const double dx = r.toAfterOic, dz = r.b.z[4] - r.b.z[2];
    r.smooth = smoothDsShape(x[2], std::max(dx, 1e-3), r.b.z[2], dz, r.b.kv, 0.0, r.b.known);
    m.msAfterOic = std::min(dx, (3 * dz + r.smooth.lambda) / 6);
    m.msBeforeTo = (3 * dz - r.smooth.lambda) / 6;
    xs[3] = x[2] + 0.5 * dx;
  }
  for (int i = 0; i < (smooth ? 2 : 4); ++i) {
    const double dx = xs[i + 1] - xs[i];
    const double stageMin = stageMinSquaredVelocity(dx, w, a[i], a[i + 1]);
    r.stageSpeedSq[i] = stageMin - stopped;
    m.minSpeedSq = std::min(m.minSpeedSq, stageMin);
    w += dx * (a[i] + a[i + 1]);
  }
  if (smooth) {
    r.smooth.v0sq = w;
    const double dsMin = smoothDsMinSpeedSq(r.smooth);
    r.stageSpeedSq[2] = r.stageSpeedSq[3] = dsMin - stopped;
    m.minSpeedSq = std::min(m.minSpeedSq, dsMin);
  }
  m.minSpeedSq -= stopped;
  return r;
}

// Every setting finite, positive where it must be, foot points in order, and the postures of
// the single support in order (the rules' first margins).
void checkSettings(const EipmParams& p, const SagittalRules& rules) {
  const std::pair<const char*, double> all[] = {
      {"mass", p.mass},   {"gravity", p.gravity}, {"height", p.height},
      {"step_length", p.stepLength}, {"heel", p.heel}, {"metatarsal", p.metatarsal},
      {"toe", p.toe},     {"pivot_height", p.pivotHeight}, {"x_oto", p.xOto},
      {"x_hr", p.xHr},   {"x_oic", p.xOic},     {"v_oto", p.vOto},
      {"s", p.s},         {"c_y", p.cY}};
  for (const auto& [name, v] : all)
    if (!std::isfinite(v)) fail(name, "must be a finite number, got " + num(v));
  if (p.mass <= 0) fail("mass", "must be > 0 kg, got " + num(p.mass));
  if (p.gravity <= 0) fail("gravity", "must be > 0 m/s^2, got " + num(p.gravity));
  if (p.height <= 0) fail("height", "COG height H must be > 0 m, got " + num(p.height));
  if (p.stepLength <= 0) fail("step_length", "must be > 0 m, got " + num(p.stepLength));
  // Legs of about the COG height cannot reach a step of more than twice it (and far longer
  // steps lose the closed forms' periodicity to rounding).
  if (p.stepLength > 2 * p.height)
    fail("step_length", "must be at most twice the COG height H = " + num(p.height) + " m, got " + num(p.stepLength));
  if (!(p.heel < p.metatarsal && p.metatarsal < p.toe))
    fail("metatarsal", "foot points must satisfy heel < metatarsal < toe, got " + num(p.heel) +
                           ", " + num(p.metatarsal) + ", " + num(p.toe));
  if (p.height + p.pivotHeight <= 0)
    fail("pivot_height", "the pivot must stay above the ground (H + r > 0), got r = " +
                             num(p.pivotHeight));
  if (!(rules.m.hrAfterOto > 0)) fail("x_hr", "COG at HR (" + num(p.xHr) + ") must lie ahead of the COG at OTO (" + num(p.xOto) + ")");
  if (!(rules.m.oicAfterHr > 0)) fail("x_oic", "COG at OIC (" + num(p.xOic) + ") must lie ahead of the COG at HR (" + num(p.xHr) + ")");
  if (!(rules.toAfterOic > 0))
    fail("x_oic", "COG at OIC (" + num(p.xOic) + ") must lie behind the COG at TO, x_oto + step_length = " +
                      num(p.xOto + p.stepLength));
  if (p.vOto <= 0) fail("v_oto", "forward COG velocity at OTO must be > 0 m/s, got " + num(p.vOto));
  if (p.s <= 0) fail("s", "lateral COG-to-ZMP distance must be > 0 m, got " + num(p.s));
  if (p.cY <= 0)
    fail("c_y", "must be > 0 so that the COG approaches the stance foot and returns, got " + num(p.cY));
}

// The smooth double support (docs/eipm.md 3.8): stages 2 (OIC -> MS) and 3 (MS -> TO) of the
// one law, MS at mid double support; t is the time at OIC.
void planSmoothDoubleSupport(const EipmParams& p, const SagittalRules& rules, EipmPlan& plan, double t) {
  auto& x = plan.xEvents;
  auto& z = plan.zmpEvents;
  auto& a = plan.aEvents;
  auto& v = plan.vEvents;
  const Postures& b = rules.b;
  if (!(rules.stageSpeedSq[2] > 0))
    fail("x_hr", "the COG stops in the double support (smooth ZMP law); raise v_oto or move the postures");
  SmoothDoubleSupport& ds = plan.smoothDs;
  ds = makeSmoothDs(x[2], x[4] - x[2], b.z[2], b.z[4] - b.z[2], b.kv, v[2] * v[2], b.known);
  z[3] = ds.zmp(0.5);
  a[3] = ds.accel(0.5);
  v[3] = std::sqrt(ds.speedSq(0.5));
  v[4] = std::sqrt(ds.speedSq(1.0));
  const double tMs = ds.timeTo(0.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 2; i < 4; ++i) {
    EipmStage& st = plan.sagittal[i];
    st = EipmStage{};
    st.t0 = t + (i == 2 ? 0.0 : tMs);
    st.duration = i == 2 ? tMs : ds.duration() - tMs;
    st.x0 = x[i];
    st.v0 = v[i];
    st.a0 = a[i];
    st.k = st.c = st.d = st.zmpSlope = st.zmpOffset = nan;
    st.sigma = 1.0;
    plan.events[i + 1] = st.t0 + st.duration;
  }
}

// Sagittal half cycle (docs/eipm.md section 3): boundary postures, stages, durations.
void planSagittal(const EipmParams& p, const SagittalRules& rules, EipmPlan& plan) {
  const double H = p.height, g = p.gravity;
  const Postures& b = rules.b;
  auto& x = plan.xEvents;
  auto& z = plan.zmpEvents;
  auto& a = plan.aEvents;
  x = b.x;
  z = b.z;
  a = b.a;
  // MS: horizontal force zero (a = 0, ZMP under the COG); x_MS from v(TO) = v(OTO).
  const double known = b.known;
  if (!(rules.accelDropRate > kMinAccelDropRate))
    fail("x_oic", "the forward acceleration at OIC (" + num(a[2]) + " m/s^2) must exceed the one at TO (" +
                      num(a[4]) + " m/s^2) for a mid double-support posture to exist");
  const bool smooth = p.smoothDoubleSupport;
  if (smooth) {
    if (!(rules.m.msAfterOic > 0 && rules.m.msBeforeTo > 0))
      fail("x_oic", "no periodic solution with the smooth double-support ZMP: its bump lambda = " +
                        num(rules.smooth.lambda) + " m would take the ZMP outside [toe, next heel] (|lambda| < 3 (L + heel - toe) = " +
                        num(3 * (b.z[4] - b.z[2])) + " m); the single support gains or loses too much speed");
    x[3] = x[2] + 0.5 * rules.toAfterOic;
  } else {
    x[3] = (x[2] * a[2] - x[4] * a[4] - known) / (a[2] - a[4]);
    z[3] = x[3];
    if (!(rules.m.msAfterOic > 0 && rules.m.msBeforeTo > 0))
      fail("x_oic", "no periodic solution: the COG at MS (" + num(x[3]) + " m) would lie outside the double support [" +
                        num(x[2]) + ", " + num(x[4]) + "]; the single support gains or loses too much speed");
  }
  // Stages: coefficients (paper eqs. 11-13 corrected), end velocity, duration.
  auto& v = plan.vEvents;
  v[0] = p.vOto;
  double t = 0.0;
  plan.events[0] = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double dx = x[i + 1] - x[i];
    EipmStage& st = plan.sagittal[i];
    if (smooth && i == 2) {
      planSmoothDoubleSupport(p, rules, plan, t);
      break;
    }
    st.t0 = t;
    st.x0 = x[i];
    st.v0 = v[i];
    st.a0 = a[i];
    st.k = (a[i + 1] - a[i]) / dx;
    st.c = H * st.k / g;
    st.d = H * (a[i] * x[i + 1] - a[i + 1] * x[i]) / (g * dx);
    st.zmpSlope = (z[i + 1] - z[i]) / dx;
    st.zmpOffset = (x[i + 1] * z[i] - x[i] * z[i + 1]) / dx;
    st.sigma = 1.0;
    const std::string where = std::string("stage ") + kStageNames[i];
    if (!(rules.stageSpeedSq[i] > 0))
      fail(i == 0 ? "v_oto" : "x_hr", "the COG stops before reaching " + std::string(kEventNames[i + 1]) +
                                          " (" + where + "); raise v_oto or move the postures");
    v[i + 1] = std::sqrt(v[i] * v[i] + dx * (a[i] + a[i + 1]));
    st.duration = stageTimeToReach(st.k, dx, v[i], v[i + 1]);
    if (!(st.duration > 0.0))
      fail("x_hr", "the COG never reaches " + std::string(kEventNames[i + 1]) + " (" + where + ")");
    t += st.duration;
    plan.events[i + 1] = t;
  }
  // Exact in exact arithmetic; settings of absurd scale (H = 1e11 m) lose it to rounding.
  if (!(std::fabs(v[4] - v[0]) <= 1e-9 * v[0])) failScale(p, "velocity");
  // Angular momentum about the COG: integrate the moments, then remove the half-cycle mean.
  double Lrun = 0.0, area = 0.0;
  t = plan.events[4];
  for (int i = 0; i < 4; ++i) {
    EipmStage& st = plan.sagittal[i];
    st.L0 = Lrun;
    if (smooth && i >= 2) {
      // L_y = L0 + m r (v - v0) (3.3 holds wherever the VPP rule does); its integral uses int v dt = dx.
      const double dx = x[i + 1] - x[i];
      area += st.L0 * st.duration + p.mass * p.pivotHeight * (dx - st.v0 * st.duration);
      Lrun = st.L0 + p.mass * p.pivotHeight * (v[i + 1] - st.v0);
      continue;
    }
    const StageEval e = evalStage(st, st.duration);
    area += stageAngularMomentumIntegral(st, e, st.duration, p.mass, g, H);
    Lrun = stageAngularMomentum(st, e, st.duration, p.mass, g, H);
  }
  const double mean = area / t;
  for (auto& st : plan.sagittal) st.L0 -= mean;
  if (!(std::fabs(Lrun) <= 1e-9 * p.mass * v[0] * H + 1e-12)) failScale(p, "angular momentum");
  plan.halfCycle = t;
}

// theta in (0, pi/2) with theta tan(theta) = q > 0 (monotone; bisection).
double solveThetaTanTheta(double q) {
  double lo = 0.0, hi = 0.5 * kPi;
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mid * std::sin(mid) - q * std::cos(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Frontal half cycle (docs/eipm.md section 4) for right stance, world lateral coordinate.
void planFrontal(const EipmParams& p, EipmPlan& plan) {
  const double H = p.height, g = p.gravity, s = p.s;
  const double tSs = plan.events[2];
  const double tau = 0.5 * (plan.halfCycle - tSs);
  const double ky = g * p.cY / H;
  // Single support symmetric about its middle: v_ex = s k_y tanh_g(T_ss / 2).
  double c[5];
  stumpff(ky * 0.25 * tSs * tSs, c);
  const double htan = 0.5 * tSs * c[1] / c[0];
  plan.vEx = s * ky * htan;
  // Double support y = -beta sin(theta t'/tau)/sin(theta): C^2 joins give theta tan theta = tau/htan.
  const double theta = solveThetaTanTheta(tau / htan);
  plan.beta = s * ky * tau * tau / (theta * theta);
  plan.stepWidth = 2.0 * (s + plan.beta);
  const double k3 = -theta * theta / (tau * tau);
  plan.c3 = -k3 * H * plan.beta / (g * s);
  // Stage 0: single support on the right foot at y = -(s + beta).
  EipmStage& ss = plan.frontal[0];
  ss.t0 = 0.0;
  ss.duration = tSs;
  ss.x0 = -plan.beta;
  ss.v0 = -plan.vEx;
  ss.a0 = ky * s;
  ss.k = ky;
  ss.c = p.cY;
  ss.d = p.cY * (s + plan.beta);
  ss.zmpSlope = 0.0;
  ss.zmpOffset = -(s + plan.beta);
  ss.sigma = -1.0;
  // Stage 1: double support, ZMP linear from the right foot to the left foot.
  EipmStage& ds = plan.frontal[1];
  ds.t0 = tSs;
  ds.duration = 2.0 * tau;
  ds.x0 = -plan.beta;
  ds.v0 = plan.vEx;
  ds.a0 = -k3 * plan.beta;
  ds.k = k3;
  ds.c = H * k3 / g;
  ds.d = 0.0;
  ds.zmpSlope = (s + plan.beta) / plan.beta;
  ds.zmpOffset = 0.0;
  ds.sigma = -1.0;
  // Angular momentum odd about mid single support; the double support returns it (even).
  ss.L0 = 0.0;
  const double dl = stageAngularMomentum(ss, evalStage(ss, tSs), tSs, p.mass, g, H);
  ss.L0 = -0.5 * dl;
  ds.L0 = 0.5 * dl;
}

}  // namespace

EipmPlan planEipm(const EipmParams& p) {
  const SagittalRules rules = sagittalRules(p, 0.0);
  checkSettings(p, rules);
  EipmPlan plan;
  plan.params = p;
  planSagittal(p, rules, plan);
  planFrontal(p, plan);
  // Derived timing: stance = one half cycle plus the preceding double support.
  const double tDs = plan.halfCycle - plan.events[2];
  plan.cycle = 2.0 * plan.halfCycle;
  plan.speed = p.stepLength / plan.halfCycle;
  plan.doubleSupportFraction = tDs / plan.cycle;
  plan.stanceFraction = (plan.halfCycle + tDs) / plan.cycle;
  return plan;
}

EipmMargins eipmMargins(const EipmParams& p, double dropFloor) { return sagittalRules(p, dropFloor).m; }

EipmSample sampleEipm(const EipmPlan& plan, double t) {
  const EipmParams& p = plan.params;
  // Cycle n, half h, time tau within the half cycle.
  const double n = std::floor(t / plan.cycle);
  double tm = t - n * plan.cycle;
  const int h = tm >= plan.halfCycle ? 1 : 0;
  double tau = tm - h * plan.halfCycle;
  if (tau < 0.0) tau = 0.0;
  if (tau > plan.halfCycle) tau = plan.halfCycle;
  // Sagittal stage and the stance ankle position.
  int i = 0;
  while (i < 3 && tau >= plan.events[i + 1]) ++i;
  const EipmStage& sg = plan.sagittal[i];
  const double ts = tau - sg.t0;
  StageEval e;
  const bool smooth = p.smoothDoubleSupport && i >= 2;
  double zmpX = 0, Ly = 0, My = 0;
  if (smooth) {
    const SmoothDoubleSupport& ds = plan.smoothDs;
    const double u = ds.progressAt(tau - plan.events[2]);
    e.x = ds.x0 + ds.dx * u;
    e.v = std::sqrt(std::max(0.0, ds.speedSq(u)));
    e.a = ds.accel(u);
    zmpX = ds.zmp(u);
    Ly = sg.L0 + p.mass * p.pivotHeight * (e.v - sg.v0);
    My = p.mass * p.pivotHeight * e.a;
  } else {
    e = evalStage(sg, ts);
    zmpX = stageZmp(sg, e.x);
    Ly = stageAngularMomentum(sg, e, ts, p.mass, p.gravity, p.height);
    My = stageMoment(sg, e, p.mass, p.gravity, p.height);
  }
  const double ankle = (2.0 * n + h) * p.stepLength;
  // Frontal stage, mirrored for the left stance half.
  const EipmStage& fr = plan.frontal[i < 2 ? 0 : 1];
  const double tf = tau - fr.t0;
  const StageEval f = evalStage(fr, tf);
  const double m = h ? -1.0 : 1.0;
  EipmSample out;
  out.t = t;
  out.half = h;
  out.tau = tau;
  out.ankle = ankle;
  out.stage = i;
  out.support = i >= 2 ? EipmSupport::kDouble : (h ? EipmSupport::kLeft : EipmSupport::kRight);
  out.cog = {ankle + e.x, m * f.x, p.height};
  out.cogVel = {e.v, m * f.v, 0.0};
  out.cogAcc = {e.a, m * f.a, 0.0};
  out.zmp = {ankle + zmpX, m * stageZmp(fr, f.x)};
  out.force = p.mass * Eigen::Vector3d(e.a, m * f.a, p.gravity);
  out.angMom = {m * stageAngularMomentum(fr, f, tf, p.mass, p.gravity, p.height), Ly, 0.0};
  out.angMomRate = {m * stageMoment(fr, f, p.mass, p.gravity, p.height), My, 0.0};
  return out;
}

double eipmEventTime(const EipmPlan& plan, int half, EipmEvent event) {
  return half * plan.halfCycle + plan.events[static_cast<int>(event)];
}

}  // namespace gaitapp
