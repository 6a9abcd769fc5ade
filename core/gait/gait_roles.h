#pragma once
// The model's parts the gait pipeline gives a role (docs/study.md, "Roles"): the pelvis (its
// coordinates' residuals), the feet and their contact geometry, the trunk, the 10
// muscle-driven coordinates and the report's muscle panels (the arms are every other
// coordinate, found as such: the IK keeps them near restingPose, core/kinematics/whole_body_ik.h). Each is found from the model (by
// the OpenSim names the gait2392 and Rajagopal families share, the knee's flexion sign from
// its range, the panels' muscles from either family's names) or declared in study.xml
// <roles>; a role the model lacks stops the study before it computes, with one line naming
// the role and what was looked for.
#include <array>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/model/model.h"

namespace gaitapp {

/// A report panel: a label and the muscles whose forces it sums (model names).
struct MusclePanel {
  std::string label;                 // e.g. "GMED"
  std::vector<std::string> muscles;  // e.g. glut_med1_r glut_med2_r glut_med3_r
};

/// Roles declared in study.xml <roles>; an empty field is found from the model.
struct RoleDeclarations {
  std::string pelvis, torso;         // body names
  SourceLoc pelvisLoc, torsoLoc;
  std::vector<std::string> driven;   // coordinate names (the paper's n_dof = 10)
  SourceLoc drivenLoc;
  std::vector<MusclePanel> panels;   // muscle names or fnmatch patterns (glmed*_r) per panel
  std::vector<SourceLoc> panelLocs;  // one per panel
};

/// Every role's part of one model, by name, each checked to exist.
struct GaitRoles {
  std::string pelvis, torso;                       // bodies (torso: "" if the model has none)
  std::array<std::string, 2> femur, talus, calcn, toes;  // right, left: leg length, ankle, the
                                                   // foot (calcn: heel contact corners; toes:
                                                   // ball and tip corners, its mtp coordinate)
  std::vector<std::string> trunk;                  // pelvis_tilt .. pelvis_tz, lumbar_* (upright posture)
  std::array<std::string, 2> knee;                 // knee coordinates
  double kneeFlexionSign = -1;                     // gait2392 -1, Rajagopal +1 (flexionSign of the knee)
  std::vector<std::string> driven;                 // muscle-driven coordinates (10)
  std::vector<MusclePanel> panels;                 // the report's 8 support-leg panels
};

/// The roles of `model`: declared ones checked, the others found. Throws InputError (one
/// line, at the declaration, else at `modelLoc`) naming the first role the model lacks.
GaitRoles findGaitRoles(const Model& model, const RoleDeclarations& declared, const SourceLoc& modelLoc);

/// The knee's flexion sign of a model (kneeFlexionSign of knee_angle_r; -1, gait2392's, when
/// the model has no knee_angle_r): flexion = sign x knee_angle.
double kneeFlexionSignOf(const Model& model);

/// The report's support-leg panels (right leg: ADDLONG, GAS, SOL, VAS, GMED, HAM, GMAX, RF),
/// each with the first family of names (gait2392, Rajagopal) whose muscles are all in
/// `muscleNames`; a panel of neither family is left out (`missing` lists its label).
std::vector<MusclePanel> supportLegPanels(const std::vector<std::string>& muscleNames,
                                          std::vector<std::string>* missing = nullptr);

}  // namespace gaitapp
