#include "core/report/study_report.h"

#include <cstdio>

#include "core/gait/gait_summary.h"
#include "core/gait/weakness_signature.h"

namespace gaitapp {

namespace {

std::string fmt(double v, const char* f) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

ReportStats writeStudyReport(const Study& study, const StudyResult& res, const std::string& outDir,
                             const ReportOptions& options) {
  const GaitResult* patho = res.pathological();
  ReportInput in(*study.model, res.normal, patho);
  in.options = options;
  in.studyName = study.spec.name;
  in.weakenedMuscles = study.weakness.names;
  in.panels = study.roles.panels;
  // The headline numbers as summary.json states them (core/gait/gait_summary.h).
  const GaitSummary normal = summarizeGait(*study.model, res.normal);
  const GaitSummary pathological = patho ? summarizeGait(*study.model, *patho) : GaitSummary();
  auto row = [&](const std::string& label, double GaitSummary::*field, const char* f) {
    std::array<std::string, 3> r{label, fmt(normal.*field, f), ""};
    if (patho) r[2] = fmt(pathological.*field, f);
    in.headline.push_back(r);
  };
  row("speed (m/s)", &GaitSummary::speed, "%.2f");
  row("trunk lateral tilt range (deg)", &GaitSummary::thoraxFrontalRange, "%.1f");
  row("frontal angular momentum p-p (kg m^2/s)", &GaitSummary::frontalAngularMomentumP2p, "%.2f");
  row("peak hip abduction moment (N m/kg)", &GaitSummary::peakHipAbductionMomentPerKg, "%.2f");
  if (!study.weakness.muscles.empty()) {
    std::array<std::string, 3> r{"weakened muscles' force integral (N s)", fmt(res.weakForceIntegralNormal, "%.1f"), ""};
    if (patho) r[2] = fmt(res.weakForceIntegralPathological, "%.1f");
    in.headline.push_back(r);
  }
  // The weakened group's signature numbers (core/gait/weakness_signature.h).
  for (const SignatureQuantity& q : weaknessSignature(study.weakness.names).quantities) {
    std::array<std::string, 3> r{q.key, fmt(q.value(res.normal), "%.3g"), ""};
    if (patho) r[2] = fmt(q.value(*patho), "%.3g");
    in.headline.push_back(r);
  }
  for (const FeasibilityViolation& v : res.feasibility.violations) in.infeasibility.push_back(describeViolation(v));
  in.dataFiles = {"summary.json", "normal/motion.mot", "normal/muscle_forces.sto", "normal/joint_torques.sto",
                  "normal/com.sto", "normal/angular_momentum.sto"};
  if (patho)
    for (const char* f : {"pathological/motion.mot", "pathological/muscle_forces.sto", "pathological/joint_torques.sto",
                          "pathological/com.sto", "pathological/angular_momentum.sto", "optimization.sto"})
      in.dataFiles.push_back(f);
  return writeReport(in, outDir);
}

}  // namespace gaitapp
