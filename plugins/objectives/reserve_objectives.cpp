// Penalties on the reserve torques of static optimization (GaitResult::reserve: the torque
// the muscles could not supply on each driven coordinate), docs/optimization.md:
//   reserve_penalty          alpha = int_0^T sum_{r in rows} rho(tau_r(t) / tau_s) dt,  s
//   muscle_capacity_penalty  the same over the rows the weakened muscles cross
//   pelvis_residual_penalty  int_0^T sum_{pelvis coordinates} (tau_c(t) / s_c)^2 dt, s: the
//                            residual the ground cannot supply (dynamic consistency), with
//                            s_c = moment_scale (N m) or force_scale (N)
// with rho(x) = x^2 (norm "squared", default: smooth where reserves switch on, so finite-
// difference gradients stay continuous) or |x| (norm "abs"), tau_s the `scale` (N m).
#include "plugins/objectives/reserve_objectives.h"

#include <cmath>
#include <set>

#include "core/objective/objective.h"
#include "core/objective/time_integral.h"

namespace gaitapp {

namespace {

class ReservePenalty : public Objective {
 public:
  ReservePenalty(const PropertyMap& props, std::string defaultLabel, bool weakenedRowsOnly)
      : elementLoc_(props.loc),
        scale_(props.getDouble("scale", 1.0)),
        weakenedRowsOnly_(weakenedRowsOnly),
        label_(props.getString("label", defaultLabel)) {
    const std::string norm = props.getString("norm", "squared");
    if (norm != "squared" && norm != "abs")
      throw InputError(props.locOf("norm"), "norm must be 'squared' or 'abs', got '" + norm + "'");
    squared_ = norm == "squared";
    if (!(scale_ > 0)) throw InputError(props.locOf("scale"), "scale must be > 0 N m");
  }

  void bind(const ObjectiveContext& context) override {
    rows_.clear();
    if (!weakenedRowsOnly_) return;
    if (context.weakenedMuscles.empty())
      throw InputError(elementLoc_, label_ + ": the study weakens no muscle (add a <weakness>)");
    rows_.insert(context.weakenedCoordinates.begin(), context.weakenedCoordinates.end());
  }

  double evaluate(const GaitResult& r) const override {
    GAITAPP_DEMAND(r.reserve.rows() == r.nframe() &&
                       r.reserve.cols() == static_cast<Eigen::Index>(r.drivenCoordinates.size()),
                   "reserve: expected " + std::to_string(r.nframe()) + " x " +
                       std::to_string(r.drivenCoordinates.size()) + ", got " + std::to_string(r.reserve.rows()) +
                       " x " + std::to_string(r.reserve.cols()));
    // Columns penalized: all, or the driven coordinates the weakened muscles cross.
    std::vector<Eigen::Index> cols;
    for (size_t c = 0; c < r.drivenCoordinates.size(); ++c)
      if (rows_.empty() || rows_.count(r.drivenCoordinates[c])) cols.push_back(static_cast<Eigen::Index>(c));
    return trapezoid(r.motion.time, [&](Eigen::Index i) {
      double s = 0;
      for (Eigen::Index c : cols) {
        const double x = r.reserve(i, c) / scale_;
        s += squared_ ? x * x : std::abs(x);
      }
      return s;
    });
  }

  std::string label() const override { return label_; }

 private:
  SourceLoc elementLoc_;
  double scale_;
  bool squared_ = true;
  bool weakenedRowsOnly_;
  std::string label_;
  std::set<std::string> rows_;  // empty: every driven coordinate
};

// The pelvis residual (the generalized forces on the pelvis coordinates, pelvis_*, after the
// ground-force split): zero for a dynamically consistent motion.
class PelvisResidualPenalty : public Objective {
 public:
  explicit PelvisResidualPenalty(const PropertyMap& props)
      : momentScale_(props.getDouble("moment_scale", 1.0)),
        forceScale_(props.getDouble("force_scale", 3.7)),
        label_(props.getString("label", "residual_penalty")) {
    if (!(momentScale_ > 0)) throw InputError(props.locOf("moment_scale"), "moment_scale must be > 0 N m");
    if (!(forceScale_ > 0)) throw InputError(props.locOf("force_scale"), "force_scale must be > 0 N");
  }

  void bind(const ObjectiveContext&) override {}

  double evaluate(const GaitResult& r) const override {
    const auto& names = r.motion.coordinates;
    GAITAPP_DEMAND(r.tau.rows() == r.nframe() && r.tau.cols() == static_cast<Eigen::Index>(names.size()),
                   "tau: expected " + std::to_string(r.nframe()) + " x " + std::to_string(names.size()));
    std::vector<std::pair<Eigen::Index, double>> cols;  // column, 1 / scale
    for (size_t c = 0; c < names.size(); ++c) {
      const std::string& n = names[c];
      if (n.rfind("pelvis_", 0) != 0) continue;
      const bool translation = n == "pelvis_tx" || n == "pelvis_ty" || n == "pelvis_tz";
      cols.push_back({static_cast<Eigen::Index>(c), 1.0 / (translation ? forceScale_ : momentScale_)});
    }
    return trapezoid(r.motion.time, [&](Eigen::Index i) {
      double s = 0;
      for (const auto& [c, inv] : cols) s += (r.tau(i, c) * inv) * (r.tau(i, c) * inv);
      return s;
    });
  }

  std::string label() const override { return label_; }

 private:
  double momentScale_, forceScale_;
  std::string label_;
};

std::vector<ParamDoc> commonDocs(const std::string& label) {
  return {
      {"norm", "'squared': rho = (tau/scale)^2 (smooth); 'abs': rho = |tau|/scale", "-", "squared"},
      {"scale", "reserve torque that counts 1 (divides tau)", "N m", "1", 1e-300, 1e300},
      {"label", "name of the term in progress lines and optimization.sto", "-", label},
  };
}

}  // namespace

void registerReserveObjectives(Registry& registry) {
  PluginInfo a;
  a.name = "reserve_penalty";
  a.summary = "paper's alpha: integral of rho(reserve/scale) summed over the driven coordinates, s";
  a.params = commonDocs("reserve_penalty");
  registry.objectives.add(a, [](const PropertyMap& p) {
    return std::unique_ptr<Objective>(new ReservePenalty(p, "reserve_penalty", false));
  });

  PluginInfo c;
  c.name = "muscle_capacity_penalty";
  c.summary =
      "weaken mode: the weakened muscles' capacity is an SO bound, their shortfall goes to reserves; integral of "
      "rho(reserve/scale) over the coordinates they cross, s";
  c.params = commonDocs("capacity_penalty");
  registry.objectives.add(c, [](const PropertyMap& p) {
    return std::unique_ptr<Objective>(new ReservePenalty(p, "capacity_penalty", true));
  });

  PluginInfo e;
  e.name = "pelvis_residual_penalty";
  e.summary = "integral of the squared pelvis residuals (moments / moment_scale, forces / force_scale), s";
  e.params = {
      {"moment_scale", "pelvis residual moment that counts 1", "N m", "1", 1e-300, 1e300},
      {"force_scale", "pelvis residual force that counts 1", "N", "3.7", 1e-300, 1e300},
      {"label", "name of the term in progress lines and optimization.sto", "-", "residual_penalty"},
  };
  registry.objectives.add(e, [](const PropertyMap& p) { return std::unique_ptr<Objective>(new PelvisResidualPenalty(p)); });
}

}  // namespace gaitapp
