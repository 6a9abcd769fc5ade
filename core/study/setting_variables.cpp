#include "core/study/setting_variables.h"

#include <algorithm>
#include <memory>

#include "core/gait/pipeline_settings_table.h"
#include "core/io/table.h"

namespace gaitapp {

namespace {

std::string range(double lo, double hi, const std::string& unit) {
  return "[" + formatDouble(lo) + ", " + formatDouble(hi) + "] " + unit;
}

// Bounds "min max" of a variable at `key` in props, checked against its declared range and
// its initial value.
PlanParameter boundedVariable(const PropertyMap& props, const std::string& key, PlanParameter v) {
  const std::vector<double> b = props.getDoubles(key);
  const SourceLoc loc = props.locOf(key);
  if (b.size() != 2 || !(b[0] <= b[1])) throw InputError(loc, "bounds of " + v.name + " must be two numbers, min <= max");
  if (b[0] < v.lower || b[1] > v.upper)
    throw InputError(loc, "bounds of " + v.name + " [" + formatDouble(b[0]) + ", " + formatDouble(b[1]) +
                              "] leave its range " + range(v.lower, v.upper, v.unit));
  if (v.value < b[0] || v.value > b[1])
    throw InputError(loc, v.name + " = " + formatDouble(v.value) + " (its setting or default) is outside its bounds " +
                              range(b[0], b[1], v.unit));
  v.lower = b[0];
  v.upper = b[1];
  return v;
}

// The planner settings of x (after np entries of p).
std::vector<std::pair<std::string, double>> plannerValues(const std::vector<SettingVariable>& vars,
                                                          const Eigen::VectorXd& x, int np) {
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < vars.size(); ++i)
    if (vars[i].owner == SettingVariable::Owner::kPlanner) out.emplace_back(vars[i].key, x[np + static_cast<int>(i)]);
  return out;
}

}  // namespace

void rejectUnknownBounds(const PropertyMap& props, const std::vector<std::string>& known, const std::string& owner) {
  for (const auto& kv : props.values) {
    if (kv.first.rfind("bounds.", 0) != 0 || std::find(known.begin(), known.end(), kv.first) != known.end()) continue;
    std::string list;
    for (const std::string& k : known)
      if (k.rfind("bounds.", 0) == 0) list += (list.empty() ? "" : ", ") + k.substr(7);
    throw InputError(props.locOf(kv.first), "<bounds> of " + owner + " names '" + kv.first.substr(7) +
                                                "', which is not a variable; variables: " + list);
  }
}

std::vector<SettingVariable> settingVariables(const StudySpec& spec, const Planner& planner,
                                              const PipelineSettings& pipeline) {
  std::vector<SettingVariable> out;
  for (const PlanParameter& v : planner.variableSettings()) {
    const std::string key = "bounds." + v.name;
    if (spec.planner.has(key))
      out.push_back({SettingVariable::Owner::kPlanner, v.name, boundedVariable(spec.planner, key, v)});
  }
  PipelineSettings s = pipeline;
  for (const PipelineSettingDef& d : pipelineSettingTable()) {
    const std::string key = std::string("bounds.") + d.key;
    if (!d.variable || !spec.pipeline.has(key)) continue;
    const PlanParameter v{d.key, d.meaning, d.unit, d.field(s), d.lower, d.upper};
    out.push_back({SettingVariable::Owner::kPipeline, d.key, boundedVariable(spec.pipeline, key, v)});
  }
  return out;
}

std::vector<PlanParameter> optimizationParameters(const Planner& planner, const std::vector<SettingVariable>& vars) {
  std::vector<PlanParameter> out = planner.parameters();
  for (const SettingVariable& v : vars) out.push_back(v.param);
  return out;
}

GaitResult evaluateWithSettings(const GaitPipeline& base, const std::vector<SettingVariable>& vars,
                                const Eigen::VectorXd& x, PipelineWorkspace& ws) {
  if (vars.empty()) return base.evaluate(x, ws);
  const int np = static_cast<int>(base.planner().parameters().size());
  if (x.size() != np + static_cast<Eigen::Index>(vars.size()))
    throw InputError("evaluateWithSettings: expected " + std::to_string(np + vars.size()) + " variables, got " +
                     std::to_string(x.size()));
  // The planner with its settings of x (the base planner when x sets none).
  const auto pv = plannerValues(vars, x, np);
  std::unique_ptr<Planner> planner = pv.empty() ? nullptr : base.planner().withSettings(pv);
  // The pipeline's settings of x on the base's, from the base's steady start (no new run-in;
  // its warning, if the base has none, stays in every result).
  PipelineSettings s = base.settings();
  if (s.steadyStart) s.storedSteadyStart = base.steadyStart();
  s.measuredHeight = base.heightFromLegs();  // the height from the legs, measured once
  for (size_t i = 0; i < vars.size(); ++i)
    if (vars[i].owner == SettingVariable::Owner::kPipeline)
      findPipelineSetting(vars[i].key)->field(s) = x[np + static_cast<int>(i)];
  checkFootMotionParams(s.foot);
  const GaitPipeline variant(base.model(), planner ? *planner : base.planner(), std::move(s));
  GaitResult r = variant.evaluate(x.head(np), ws);
  r.p = x;
  for (const SettingVariable& v : vars) r.parameterNames.push_back(v.param.name);
  return r;
}

OuterConstraints settingConstraints(const Planner& planner, const std::vector<SettingVariable>& vars) {
  OuterConstraints c = OuterConstraints::of(planner);
  const int np = static_cast<int>(planner.parameters().size());
  bool any = false;
  for (const SettingVariable& v : vars) any = any || v.owner == SettingVariable::Owner::kPlanner;
  if (vars.empty()) return c;
  // Values clamped into the variables' declared ranges (a finite-difference step of the
  // Jacobian may pass a bound by 1e-6 of the span); g never throws.
  const std::vector<PlanParameter> declared = planner.variableSettings();
  c.values = [&planner, vars, np, any, declared](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    if (!any) return planner.constraintValues(x.head(np), g);
    auto pv = plannerValues(vars, x, np);
    for (auto& [name, value] : pv)
      for (const PlanParameter& d : declared)
        if (d.name == name) value = std::clamp(value, d.lower, d.upper);
    planner.withSettings(pv)->constraintValues(x.head(np), g);
  };
  return c;
}

}  // namespace gaitapp
