// The `eipm` planner plugin: wraps core/plan/eipm (closed-form EIPM, docs/eipm.md) behind the
// Planner interface, in OpenSim's ground frame.
#include "plugins/planners/eipm_planner.h"

#include <algorithm>
#include <cmath>

#include "core/plan/eipm.h"
#include "core/plan/planner.h"
#include "core/plan/vertical_motion.h"

namespace gaitapp {

namespace {

// EIPM world (x forward, y left, z up) -> OpenSim ground (x forward, y up, z right).
Eigen::Vector3d toGround(const Eigen::Vector3d& e) { return Eigen::Vector3d(e.x(), e.z(), -e.y()); }

// [dep] A vertical COG motion on the EIPM's constant height H (core/plan/vertical_motion.h,
// docs/eipm.md "Vertical COG motion"): the planned height z(t) and the angular momentum that
// keeps the ground force at the EIPM's ZMP under that height. The constant profile is the
// paper's EIPM, sampled in closed form.
class EipmGaitPlan : public GaitPlan {
 public:
  EipmGaitPlan(EipmPlan plan, const VerticalProfile& profile)
      : plan_(std::move(plan)), vertical_(plan_, profile), varying_(profile.kind != VerticalProfile::Kind::kConstant) {}
  EipmGaitPlan(const EipmGaitPlan&) = delete;
  EipmGaitPlan& operator=(const EipmGaitPlan&) = delete;
  double cycleTime() const override { return plan_.cycle; }
  double speed() const override { return plan_.speed; }
  double stepLength() const override { return plan_.params.stepLength; }
  double stepWidth() const override { return plan_.stepWidth; }
  double stanceFraction() const override { return plan_.stanceFraction; }

  void sample(double t, PlanSample& out) const override {
    EipmSample s = sampleEipm(plan_, t);
    if (varying_) {
      const HeightSample h = vertical_.height(s.tau, s.cog.x() - s.ankle, s.cogVel.x(), s.cogAcc.x());
      s.cog.z() = h.z;
      s.cogVel.z() = h.zd;
      s.cogAcc.z() = h.zdd;
      s.force.z() = plan_.params.mass * (plan_.params.gravity + h.zdd);
      vertical_.momentum(s.tau, s.half, s.angMom, s.angMomRate);
    }
    out.cog = toGround(s.cog);
    out.cogVel = toGround(s.cogVel);
    out.cogAcc = toGround(s.cogAcc);
    out.zmp = toGround(Eigen::Vector3d(s.zmp.x(), s.zmp.y(), 0));
    out.force = toGround(s.force);
    out.angMom = toGround(s.angMom);
    out.angMomRate = toGround(s.angMomRate);
    out.stance = {s.support != EipmSupport::kLeft, s.support != EipmSupport::kRight};
  }

  // Right foot: stance in half cycle 0 (from OIC of the previous half 1 to TO); left: half 1.
  std::vector<StanceKeyframes> stancePhases(int side, double t0, double t1) const override {
    const double T = plan_.cycle, h = plan_.halfCycle, L = plan_.params.stepLength;
    const double lateral = 0.5 * plan_.stepWidth;
    std::vector<StanceKeyframes> out;
    for (int n = static_cast<int>(std::floor(t0 / T)) - 1; n <= static_cast<int>(std::ceil(t1 / T)) + 1; ++n) {
      const double start = n * T + side * h;  // OTO of the stance half cycle
      StanceKeyframes k;
      k.tIc = start - h + plan_.events[2];
      k.tFf = start;
      k.tHr = start + plan_.events[1];
      k.tTo = start + h;
      k.x = (2 * n + side) * L;
      k.z = side == 0 ? lateral : -lateral;
      // One phase beyond t1 on either side, so that a swing near the ends has its next contact.
      if (k.tTo >= t0 - h && k.tIc <= t1 + h) out.push_back(k);
    }
    return out;
  }

  const EipmPlan& eipm() const { return plan_; }

  // Lateral margin of the planned ZMP inside the double-support polygon (docs/eipm.md 3.7):
  // the trailing toes and the leading heel, each +-halfWidth wide, span the parallelogram
  // whose centre line runs from (toe, trailing foot) to (L + heel, leading foot); the ZMP
  // implied by the planned force and moment must stay within halfWidth of that line. Right
  // stance half cycle (the left one is its mirror image), ground frame. Nothing allocated.
  double supportMargin(double halfWidth) const {
    const EipmParams& e = plan_.params;
    const double lateral = 0.5 * plan_.stepWidth;
    const double back = e.toe, front = e.stepLength + e.heel;  // rel. the right ankle at x = 0
    // 24 samples in each double-support stage (OIC->MS, MS->TO: the second can be very short
    // and carries the ZMP's jump to the leading heel), and TO itself.
    constexpr int kPerStage = 24;
    double worst = 0;
    PlanSample s;
    for (int k = 0; k <= 2 * kPerStage; ++k) {
      const int stage = 2 + std::min(k / kPerStage, 1);
      const double t0 = plan_.events[stage], t1 = plan_.events[stage + 1];
      const double t = k < 2 * kPerStage ? t0 + (t1 - t0) * (k % kPerStage) / kPerStage : t1 - 1e-9 * (t1 - t0);
      sample(t, s);
      // (zmp - cog) x F = Ldot with zmp on the ground (y = 0).
      const double ry = -s.cog.y();
      const double zx = s.cog.x() + (s.angMomRate.z() + ry * s.force.x()) / s.force.y();
      const double zz = s.cog.z() + (ry * s.force.z() - s.angMomRate.x()) / s.force.y();
      const double u = std::clamp((zx - back) / (front - back), 0.0, 1.0);
      worst = std::max(worst, std::abs(zz - lateral * (1.0 - 2.0 * u)));  // right foot at +lateral
    }
    return halfWidth - worst;
  }

 private:
  EipmPlan plan_;
  VerticalMotion vertical_;
  bool varying_;
};

// The vertical COG profile from the study: vertical_profile = constant | cosine | arc
// (default: cosine when vertical_amplitude is given, else constant).
VerticalProfile readVerticalProfile(const PropertyMap& props) {
  VerticalProfile v;
  const std::string kind = props.getString("vertical_profile", props.has("vertical_amplitude") ? "cosine" : "constant");
  if (kind == "constant") {
    v.kind = VerticalProfile::Kind::kConstant;
  } else if (kind == "cosine") {
    v.kind = VerticalProfile::Kind::kCosine;
    v.amplitude = props.getDouble("vertical_amplitude", 0.0);
    if (!(v.amplitude >= 0 && v.amplitude < 0.1))
      throw InputError(props.locOf("vertical_amplitude"), "vertical_amplitude must be in [0, 0.1) m");
  } else if (kind == "arc") {
    v.kind = VerticalProfile::Kind::kArc;
    if (!props.has("vertical_radius"))
      throw InputError(props.locOf("vertical_profile"), "vertical_profile arc needs vertical_radius (m)");
    v.radius = props.getDouble("vertical_radius", 0.0);
    v.apex = props.getDouble("vertical_apex", 0.0);
    if (!(v.radius > 0 && std::isfinite(v.radius)))
      throw InputError(props.locOf("vertical_radius"), "vertical_radius must be > 0 m");
    if (!std::isfinite(v.apex)) throw InputError(props.locOf("vertical_apex"), "vertical_apex must be finite");
  } else {
    throw InputError(props.locOf("vertical_profile"),
                     "vertical_profile must be constant, cosine or arc, got '" + kind + "'");
  }
  v.zmpLateralLimit = props.getDouble("zmp_lateral_limit", v.zmpLateralLimit);
  if (!(v.zmpLateralLimit >= 0))
    throw InputError(props.locOf("zmp_lateral_limit"), "zmp_lateral_limit must be >= 0 m");
  if (v.kind != VerticalProfile::Kind::kCosine && props.has("vertical_amplitude"))
    throw InputError(props.locOf("vertical_amplitude"), "vertical_amplitude applies to vertical_profile cosine only");
  if (v.kind != VerticalProfile::Kind::kArc && (props.has("vertical_radius") || props.has("vertical_apex")))
    throw InputError(props.locOf(props.has("vertical_radius") ? "vertical_radius" : "vertical_apex"),
                     "vertical_radius and vertical_apex apply to vertical_profile arc only");
  return v;
}

struct ParamDef {
  const char* name;
  const char* meaning;
  const char* unit;
  double EipmParams::*field;
  double lower, upper;
};

// The six parameters p of the paper (A1, A2) with default bounds.
const ParamDef kParams[] = {
    {"x_oto", "COG x at other-toe-off, from the stance ankle", "m", &EipmParams::xOto, -0.40, 0.0},
    {"x_hr", "COG x at heel rise, from the stance ankle", "m", &EipmParams::xHr, 0.0, 0.40},
    {"x_oic", "COG x at opposite initial contact, from the stance ankle", "m", &EipmParams::xOic, 0.10, 0.60},
    {"v_oto", "forward COG velocity at other-toe-off", "m/s", &EipmParams::vOto, 0.5, 2.5},
    {"s", "lateral COG-to-stance-ZMP distance at OTO and OIC (feet 2s+2beta apart)", "m", &EipmParams::s, 0.01, 0.20},
    {"c_y", "frontal ground-force direction coefficient (1: force through the COG)", "-", &EipmParams::cY, 0.2, 4.0},
};

// Fixed settings read from the study (mass, gravity and foot geometry come from the model).
struct SettingDef {
  const char* name;
  const char* meaning;
  const char* unit;
  double EipmParams::*field;
};
const SettingDef kSettings[] = {
    {"mass", "body mass (default: the model's)", "kg", &EipmParams::mass},
    {"gravity", "gravitational acceleration (default: the model's)", "m/s^2", &EipmParams::gravity},
    {"height", "COG height H", "m", &EipmParams::height},
    {"step_length", "ankle-to-ankle distance of one step", "m", &EipmParams::stepLength},
    {"heel", "heel relative to the ankle, forward (default: the model's foot)", "m", &EipmParams::heel},
    {"metatarsal", "metatarsal heads relative to the ankle (default: the model's foot)", "m", &EipmParams::metatarsal},
    {"toe", "toe tip relative to the ankle (default: the model's foot)", "m", &EipmParams::toe},
    {"pivot_height", "sagittal ground force passes this far above the COG (docs/eipm.md)", "m",
     &EipmParams::pivotHeight},
};

// The settings a study may vary in the outer optimization (docs/study.md, "Variable
// settings"), one line each: name, meaning, unit, the range every value must stay in, the
// vertical profile it belongs to (kConstant: any), and the field it sets.
using Kind = VerticalProfile::Kind;
struct VariableDef {
  const char* name;
  const char* meaning;
  const char* unit;
  double lower, upper;
  Kind profile;
  double& (*field)(EipmParams&, VerticalProfile&);
};
const VariableDef kVariables[] = {
    {"height", "COG height H (the top of the vertical profile)", "m", 0.6, 1.3, Kind::kConstant,
     [](EipmParams& e, VerticalProfile&) -> double& { return e.height; }},
    {"step_length", "ankle-to-ankle step", "m", 0.2, 1.2, Kind::kConstant,
     [](EipmParams& e, VerticalProfile&) -> double& { return e.stepLength; }},
    {"pivot_height", "pivot of the sagittal ground force above the COG", "m", 0.0, 0.6, Kind::kConstant,
     [](EipmParams& e, VerticalProfile&) -> double& { return e.pivotHeight; }},
    {"vertical_amplitude", "cosine profile's excursion about H", "m", 0.0, 0.099, Kind::kCosine,
     [](EipmParams&, VerticalProfile& v) -> double& { return v.amplitude; }},
    {"vertical_radius", "arc profile's vault radius", "m", 0.5, 5.0, Kind::kArc,
     [](EipmParams&, VerticalProfile& v) -> double& { return v.radius; }},
    {"vertical_apex", "arc profile's apex, COG x from the stance ankle", "m", -0.3, 0.3, Kind::kArc,
     [](EipmParams&, VerticalProfile& v) -> double& { return v.apex; }},
};

// The constraints g(p) >= 0 (docs/eipm.md 3.6-3.7); g = margin - clearance. Clearances: 1 cm
// between the single-support postures and for the acceleration drop (also the floor of the
// MS margins' denominator), 5 mm for MS inside the double support, v >= 0.1 m/s, and the 1 cm
// that zmp_lateral_limit also keeps from the foot's edge.
constexpr double kDropFloor = 0.01;
enum Constraint { kHrAfterOto, kOicAfterHr, kAccelDrop, kMsAfterOic, kMsBeforeTo, kMinSpeed, kZmpSupport, kArcReach };
const PlanConstraint kConstraints[] = {
    {"hr_after_oto", "COG at HR ahead of the COG at OTO: x_hr - x_oto", "m", 0.01, true},
    {"oic_after_hr", "COG at OIC ahead of the COG at HR: x_oic - x_hr", "m", 0.01, true},
    {"accel_drop", "forward acceleration at OIC above the one at TO, (a_OIC - a_TO) / k_v", "m", kDropFloor, true},
    {"ms_after_oic", "COG at MS (periodicity) ahead of the COG at OIC: x_MS - x_oic", "m", 0.005, true},
    {"ms_before_to", "COG at MS behind the COG at TO: x_oto + L - x_MS", "m", 0.005, true},
    {"min_speed_sq", "smallest squared forward COG velocity over the half cycle", "m^2/s^2", 0.01, true},
    {"zmp_support", "planned ZMP inside the double-support polygon (trailing toes, leading heel): lateral margin",
     "m", 0.01, false},
    {"arc_reach", "arc profile: vertical_radius beyond the COG's distance from the apex at OTO and OIC", "m", 0.01,
     true},
};

class EipmPlanner : public Planner {
 public:
  explicit EipmPlanner(const PropertyMap& props) {
    for (const auto& s : kSettings) base_.*s.field = props.getDouble(s.name, base_.*s.field);
    halfWidth_ = props.getDouble("foot_half_width", halfWidth_);
    if (!(halfWidth_ > 0 && std::isfinite(halfWidth_)))
      throw InputError(props.locOf("foot_half_width"), "foot_half_width must be > 0 m");
    vertical_ = readVerticalProfile(props);
    // The double-support ZMP law (docs/eipm.md 3.8).
    const std::string ds = props.getString("double_support_zmp", "linear");
    if (ds != "linear" && ds != "smooth")
      throw InputError(props.locOf("double_support_zmp"), "double_support_zmp must be linear or smooth, got '" + ds + "'");
    base_.smoothDoubleSupport = ds == "smooth";
    for (const auto& c : kConstraints)
      if (&c != &kConstraints[kArcReach] || vertical_.kind == VerticalProfile::Kind::kArc) constraints_.push_back(c);
    for (const auto& d : kParams) {
      PlanParameter p{d.name, d.meaning, d.unit, props.getDouble(d.name, base_.*d.field), d.lower, d.upper};
      std::string bk = std::string("bounds.") + d.name;
      if (props.has(bk)) {
        std::vector<double> b = props.getDoubles(bk);
        if (b.size() != 2 || !(b[0] <= b[1]))
          throw InputError(props.locOf(bk), std::string("bounds of ") + d.name + " must be two numbers, min <= max");
        p.lower = b[0];
        p.upper = b[1];
      }
      if (p.value < p.lower || p.value > p.upper)
        throw InputError(props.locOf(props.has(d.name) ? d.name : bk),
                         std::string("eipm parameter ") + d.name + " = " + std::to_string(p.value) +
                             " is outside its bounds [" + std::to_string(p.lower) + ", " + std::to_string(p.upper) + "]");
      params_.push_back(p);
    }
    // Fail early: the initial p must plan; errors point at the study element they name.
    Eigen::VectorXd p0(params_.size());
    for (size_t i = 0; i < params_.size(); ++i) p0[i] = params_[i].value;
    try {
      plan(p0);
    } catch (const InputError& e) {
      std::string key = e.loc().element;
      if (key.rfind("eipm.", 0) == 0) key = key.substr(5);
      SourceLoc loc = props.has(key) ? props.locOf(key) : props.loc;
      throw InputError(loc, "eipm " + key + ": " + e.message());
    }
  }

  const std::vector<PlanParameter>& parameters() const override { return params_; }

  std::unique_ptr<GaitPlan> plan(const Eigen::VectorXd& p) const override {
    return std::make_unique<EipmGaitPlan>(planEipm(paramsOf(p)), vertical_);
  }

  std::unique_ptr<GaitPlan> planWithHeight(const Eigen::VectorXd& p, std::shared_ptr<const PhaseHeight> height) const override {
    VerticalProfile v = vertical_;
    v.kind = VerticalProfile::Kind::kTable;
    v.table = std::move(height);
    return std::make_unique<EipmGaitPlan>(planEipm(paramsOf(p)), v);
  }

  const std::vector<PlanConstraint>& constraints() const override { return constraints_; }

  std::vector<PlanParameter> variableSettings() const override {
    std::vector<PlanParameter> out;
    EipmParams e = base_;
    VerticalProfile v = vertical_;
    for (const VariableDef& d : kVariables)
      if (d.profile == Kind::kConstant || d.profile == vertical_.kind)
        out.push_back({d.name, d.meaning, d.unit, d.field(e, v), d.lower, d.upper});
    return out;
  }

  std::unique_ptr<Planner> withSettings(const std::vector<std::pair<std::string, double>>& values) const override {
    auto copy = std::make_unique<EipmPlanner>(*this);
    for (const auto& [name, value] : values) {
      const VariableDef* d = nullptr;
      for (const VariableDef& k : kVariables)
        if (name == k.name && (k.profile == Kind::kConstant || k.profile == vertical_.kind)) d = &k;
      if (!d) throw InputError("eipm: '" + name + "' is not a variable setting");
      if (!(value >= d->lower && value <= d->upper))
        throw InputError("eipm: " + name + " = " + std::to_string(value) + " is outside [" + std::to_string(d->lower) +
                         ", " + std::to_string(d->upper) + "] " + d->unit);
      d->field(copy->base_, copy->vertical_) = value;
    }
    return copy;
  }

  void constraintValues(const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
    const EipmParams e = paramsOf(p);
    const EipmMargins m = eipmMargins(e, kDropFloor);
    double margin[8] = {m.hrAfterOto, m.oicAfterHr, m.accelDrop, m.msAfterOic,
                        m.msBeforeTo, m.minSpeedSq, -halfWidth_, 0.0};
    // The arc reaches the COG at OTO and OIC (core/plan/vertical_motion.cpp).
    margin[kArcReach] = vertical_.radius - std::max(std::abs(e.xOto - vertical_.apex), std::abs(e.xOic - vertical_.apex));
    // The ZMP margin needs the plan; where there is none it is -foot_half_width (sign only).
    bool plannable = true;
    for (size_t j = 0; j < constraints_.size(); ++j)
      if (constraints_[j].hard) plannable = plannable && margin[j] > 0;
    if (plannable) {
      try {
        margin[kZmpSupport] = EipmGaitPlan(planEipm(e), vertical_).supportMargin(halfWidth_);
      } catch (const InputError&) {
        margin[kZmpSupport] = -halfWidth_;
      }
    }
    g.resize(static_cast<Eigen::Index>(constraints_.size()));
    for (Eigen::Index j = 0; j < g.size(); ++j) g[j] = margin[j] - constraints_[j].clearance;
  }

 private:
  // The study's settings with p (same order as parameters()) in place.
  EipmParams paramsOf(const Eigen::VectorXd& p) const {
    if (p.size() != static_cast<Eigen::Index>(params_.size()))
      throw InputError("eipm: expected " + std::to_string(params_.size()) + " parameters, got " + std::to_string(p.size()));
    EipmParams e = base_;
    for (size_t i = 0; i < params_.size(); ++i) e.*kParams[i].field = p[i];
    return e;
  }

  EipmParams base_;
  double halfWidth_ = 0.04;  // foot half width for the support polygon, m
  std::vector<PlanConstraint> constraints_;
  VerticalProfile vertical_;  // planned COG height profile
  std::vector<PlanParameter> params_;
};

}  // namespace

void registerEipmPlanner(Registry& registry) {
  PluginInfo info;
  info.name = "eipm";
  info.summary = "Enhanced Inverted Pendulum Model gait planner (Komura et al. A1-A2; docs/eipm.md)";
  EipmParams d;
  for (const auto& s : kSettings) info.params.push_back({s.name, s.meaning, s.unit, std::to_string(d.*s.field)});
  info.params.push_back({"vertical_profile", "planned COG height: constant (the paper's H), cosine or arc "
                         "(docs/eipm.md, Vertical COG motion)", "-", "constant"});
  info.params.push_back({"double_support_zmp", "double-support ZMP law: linear (affine in x per stage, the paper's) or "
                         "smooth (leaves the toe and reaches the next heel with zero rate; docs/eipm.md 3.8)", "-", "linear"});
  info.params.push_back({"vertical_amplitude", "cosine profile: excursion about H, highest at mid single support",
                         "m", "0", 0, 0.1});
  info.params.push_back({"vertical_radius", "arc profile: radius of the single-support vault over the stance ankle "
                         "(H is its top)", "m", "-"});
  info.params.push_back({"vertical_apex", "arc profile: COG x (rel. stance ankle) at the top of the vault", "m", "0"});
  info.params.push_back({"foot_half_width", "half width of the feet's contact for the double-support ZMP constraint "
                         "(default: the pipeline's foot half_width)", "m", "0.04", 0, 1e300});
  info.params.push_back({"zmp_lateral_limit", "varying height: largest lateral ZMP offset from the stance foot's line "
                         "in single support (docs/eipm.md)", "m", "0.03", 0, 1e300});
  for (const auto& p : kParams)
    info.params.push_back({p.name, std::string("p: ") + p.meaning, p.unit, std::to_string(d.*p.field), p.lower, p.upper});
  registry.planners.add(info, [](const PropertyMap& props) { return std::unique_ptr<Planner>(new EipmPlanner(props)); });
}

}  // namespace gaitapp
