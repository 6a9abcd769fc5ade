#include "core/gait/gait_roles.h"

#include <algorithm>

#include "core/gait/stance_knee.h"
#include "core/objective/name_patterns.h"

namespace gaitapp {

namespace {

const char* const kSide[2] = {"_r", "_l"};

// The support-leg panels, each with its names in the gait2392 family, then the Rajagopal one.
struct PanelFamilies {
  const char* label;
  std::vector<std::vector<std::string>> families;
};

const std::vector<PanelFamilies>& panelTable() {
  static const std::vector<PanelFamilies> t = {
      {"ADDLONG", {{"add_long_r"}, {"addlong_r"}}},
      {"GAS", {{"med_gas_r", "lat_gas_r"}, {"gasmed_r", "gaslat_r"}}},
      {"SOL", {{"soleus_r"}}},
      {"VAS", {{"vas_med_r", "vas_int_r", "vas_lat_r"}, {"vasmed_r", "vasint_r", "vaslat_r"}}},
      {"GMED", {{"glut_med1_r", "glut_med2_r", "glut_med3_r"}, {"glmed1_r", "glmed2_r", "glmed3_r"}}},
      {"HAM", {{"semimem_r", "semiten_r", "bifemlh_r", "bifemsh_r"}, {"semimem_r", "semiten_r", "bflh_r", "bfsh_r"}}},
      {"GMAX", {{"glut_max1_r", "glut_max2_r", "glut_max3_r"}, {"glmax1_r", "glmax2_r", "glmax3_r"}}},
      {"RF", {{"rect_fem_r"}, {"recfem_r"}}},
  };
  return t;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace

std::vector<MusclePanel> supportLegPanels(const std::vector<std::string>& muscleNames, std::vector<std::string>* missing) {
  auto has = [&](const std::string& m) { return std::find(muscleNames.begin(), muscleNames.end(), m) != muscleNames.end(); };
  std::vector<MusclePanel> out;
  for (const PanelFamilies& p : panelTable()) {
    const auto f = std::find_if(p.families.begin(), p.families.end(),
                                [&](const std::vector<std::string>& names) { return std::all_of(names.begin(), names.end(), has); });
    if (f != p.families.end()) {
      out.push_back({p.label, *f});
    } else if (missing) {
      std::string names;
      for (const auto& family : p.families) names += (names.empty() ? "" : " or ") + joined(family);
      missing->push_back(std::string(p.label) + "' (muscles " + names + ")");
    }
  }
  return out;
}

double kneeFlexionSignOf(const Model& model) {
  const int k = model.coordinateIndex("knee_angle_r");
  return k < 0 ? -1.0 : flexionSign(model.coordinates()[k]);
}

GaitRoles findGaitRoles(const Model& model, const RoleDeclarations& declared, const SourceLoc& modelLoc) {
  const std::string who = "model '" + model.name() + "'";
  auto fail = [&](const SourceLoc& loc, const std::string& role, const std::string& what) {
    const bool declaredHere = !loc.file.empty();
    throw InputError(declaredHere ? loc : modelLoc, who + " has no " + what + " for the gait role '" + role + "' (" +
                                                        (declaredHere ? "" : "declare it in <roles>, ") + "docs/study.md \"Roles\")");
  };
  auto body = [&](const std::string& role, const std::string& name, const SourceLoc& loc = {}) {
    if (model.bodyIndex(name) < 0) fail(loc, role, "body '" + name + "'");
    return name;
  };
  auto coordinate = [&](const std::string& role, const std::string& name, const SourceLoc& loc = {}) {
    if (model.coordinateIndex(name) < 0) fail(loc, role, "coordinate '" + name + "'");
    return name;
  };
  GaitRoles r;
  r.pelvis = body("pelvis", declared.pelvis.empty() ? "pelvis" : declared.pelvis, declared.pelvisLoc);
  // The torso is optional when found (no trunk tilt), required when declared.
  if (!declared.torso.empty()) r.torso = body("torso", declared.torso, declared.torsoLoc);
  else if (model.bodyIndex("torso") >= 0) r.torso = "torso";
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "right" : "left";
    r.femur[s] = body(side + " femur (hip centre)", std::string("femur") + kSide[s]);
    r.talus[s] = body(side + " talus (ankle centre)", std::string("talus") + kSide[s]);
    r.calcn[s] = body(side + " foot (heel contact)", std::string("calcn") + kSide[s]);
    r.toes[s] = body(side + " toes (ball and tip contact)", std::string("toes") + kSide[s]);
    r.knee[s] = coordinate(side + " knee", std::string("knee_angle") + kSide[s]);
  }
  r.kneeFlexionSign = kneeFlexionSignOf(model);
  for (const char* c : {"pelvis_tilt", "pelvis_list", "pelvis_rotation", "pelvis_tx", "pelvis_ty", "pelvis_tz",
                        "lumbar_extension", "lumbar_bending", "lumbar_rotation"})
    r.trunk.push_back(coordinate(std::string(c).rfind("pelvis", 0) == 0 ? "pelvis" : "trunk", c));
  if (declared.driven.empty()) {
    for (int s = 0; s < 2; ++s)
      for (const char* c : {"hip_flexion", "hip_adduction", "hip_rotation", "knee_angle", "ankle_angle"})
        r.driven.push_back(coordinate("muscle-driven coordinates", c + std::string(kSide[s])));
  } else {
    for (const std::string& c : declared.driven) r.driven.push_back(coordinate("muscle-driven coordinates", c, declared.drivenLoc));
  }
  std::vector<std::string> muscles;
  for (const auto& m : model.muscles()) muscles.push_back(m.name);
  if (declared.panels.empty()) {
    std::vector<std::string> missing;
    r.panels = supportLegPanels(muscles, &missing);
    if (!missing.empty())
      throw InputError(modelLoc, who + " has no muscles for the gait role 'report panel " + missing[0] +
                                     " (declare it in <roles>, docs/study.md \"Roles\")");
  } else {
    for (size_t k = 0; k < declared.panels.size(); ++k) {
      MusclePanel p{declared.panels[k].label, {}};
      for (int i : matchNames(muscles, declared.panels[k].muscles, declared.panelLocs[k], "muscle"))
        p.muscles.push_back(muscles[i]);
      r.panels.push_back(std::move(p));
    }
  }
  return r;
}

}  // namespace gaitapp
