// The pipeline's roles (core/gait/gait_roles.h): found on the bundled model and on
// Rajagopal2016 (../shared, skipped without it), declared ones checked, and a missing role
// named in one line.
#include "core/gait/gait_roles.h"

#include <gtest/gtest.h>

#include "core/kinematics/whole_body_ik.h"
#include "core/model/osim_reader.h"
#include "core/study/study_spec.h"
#include "test_support.h"

namespace gaitapp {
namespace {

const SourceLoc kModelLoc{"study.xml", 3, "model"};

std::unique_ptr<Model> bundled() { return loadModel(bundledModelPath(), test::builtinRegistry()); }

// The bundled model's file with every `from` renamed `to` (a model lacking that role's name).
std::unique_ptr<Model> renamed(const std::string& from, const std::string& to) {
  std::string text = test::slurp(bundledModelPath());
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return Model::build(readOsimText(text, "renamed.osim"), test::builtinRegistry());
}

TEST(GaitRoles, FoundOnTheBundledModel) {
  const auto model = bundled();
  const GaitRoles r = findGaitRoles(*model, {}, kModelLoc);
  EXPECT_EQ(r.pelvis, "pelvis");
  EXPECT_EQ(r.torso, "torso");
  EXPECT_EQ(r.calcn[1], "calcn_l");
  EXPECT_EQ(r.toes[0], "toes_r");
  EXPECT_EQ(r.kneeFlexionSign, -1);  // gait2392: flexion is the negative knee angle
  ASSERT_EQ(r.driven.size(), 10u);
  EXPECT_EQ(r.driven[3], "knee_angle_r");
  EXPECT_EQ(r.driven[9], "ankle_angle_l");
  EXPECT_EQ(r.trunk.size(), 9u);
  ASSERT_EQ(r.panels.size(), 8u);
  EXPECT_EQ(r.panels[4].label, "GMED");
  EXPECT_EQ(r.panels[4].muscles, (std::vector<std::string>{"glut_med1_r", "glut_med2_r", "glut_med3_r"}));
}

TEST(GaitRoles, FoundOnRajagopal2016) {
  GAITAPP_REQUIRE_SHARED(path, "reference/opensim-models/models/Rajagopal2016.osim");
  const auto model = loadModel(path, test::builtinRegistry());
  const GaitRoles r = findGaitRoles(*model, {}, kModelLoc);
  EXPECT_EQ(r.kneeFlexionSign, 1);  // Rajagopal: knee_angle in [0, 2.09], flexion positive
  ASSERT_EQ(r.panels.size(), 8u);
  EXPECT_EQ(r.panels[4].muscles, (std::vector<std::string>{"glmed1_r", "glmed2_r", "glmed3_r"}));
  EXPECT_EQ(r.panels[5].muscles, (std::vector<std::string>{"semimem_r", "semiten_r", "bflh_r", "bfsh_r"}));
  EXPECT_EQ(r.panels[7].muscles, (std::vector<std::string>{"recfem_r"}));
}

TEST(GaitRoles, AMissingFootIsNamedInOneLine) {
  const auto model = renamed("talus_l", "astragalus_l");
  const std::string e = test::inputErrorOf([&] { findGaitRoles(*model, {}, kModelLoc); });
  EXPECT_NE(e.find("study.xml:3: <model>:"), std::string::npos) << e;
  EXPECT_NE(e.find("no body 'talus_l' for the gait role 'left talus (ankle centre)'"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(GaitRoles, AMissingPanelIsNamedWithBothFamilies) {
  const auto model = renamed("rect_fem_r", "rectus_r");
  const std::string e = test::inputErrorOf([&] { findGaitRoles(*model, {}, kModelLoc); });
  EXPECT_NE(e.find("gait role 'report panel RF' (muscles rect_fem_r or recfem_r)"), std::string::npos) << e;
  // Declared panels replace the found ones.
  RoleDeclarations d;
  d.panels = {{"RF", {"rectus_r"}}, {"GMED", {"glut_med*_r"}}};
  d.panelLocs = {{"study.xml", 9, "panel"}, {"study.xml", 10, "panel"}};
  const GaitRoles r = findGaitRoles(*model, d, kModelLoc);
  ASSERT_EQ(r.panels.size(), 2u);
  EXPECT_EQ(r.panels[0].muscles, std::vector<std::string>{"rectus_r"});
  EXPECT_EQ(r.panels[1].muscles.size(), 3u);
}

TEST(GaitRoles, DeclaredRolesAreCheckedAtTheirLine) {
  const auto model = bundled();
  RoleDeclarations d;
  d.driven = {"hip_flexion_r", "knee_angle_r", "elbow_r"};
  d.drivenLoc = {"study.xml", 7, "driven"};
  std::string e = test::inputErrorOf([&] { findGaitRoles(*model, d, kModelLoc); });
  EXPECT_NE(e.find("study.xml:7: <driven>: model 'komura2004_29dof86' has no coordinate 'elbow_r' for the gait role "
                   "'muscle-driven coordinates'"),
            std::string::npos)
      << e;
  d = {};
  d.pelvis = "hips";
  d.pelvisLoc = {"study.xml", 5, "pelvis"};
  e = test::inputErrorOf([&] { findGaitRoles(*model, d, kModelLoc); });
  EXPECT_NE(e.find("study.xml:5: <pelvis>:"), std::string::npos) << e;
  d = {};
  d.panels = {{"GMED", {"no_such*"}}};
  d.panelLocs = {{"study.xml", 8, "panel"}};
  e = test::inputErrorOf([&] { findGaitRoles(*model, d, kModelLoc); });
  EXPECT_NE(e.find("study.xml:8: <panel>:"), std::string::npos) << e;
  // Declared driven coordinates are taken as given.
  d = {};
  d.driven = {"hip_flexion_r", "hip_flexion_l"};
  EXPECT_EQ(findGaitRoles(*model, d, kModelLoc).driven, d.driven);
}

TEST(GaitRoles, StudyFileDeclaresRoles) {
  const StudySpec s = parseStudy(
      "<GaitStudy>\n<planner type=\"eipm\"/>\n<roles>\n<pelvis>pelvis</pelvis>\n<driven>hip_flexion_r knee_angle_r</driven>\n"
      "<panel label=\"GMED\">glut_med*_r</panel>\n<panel label=\"SOL\">soleus_r</panel>\n</roles>\n</GaitStudy>\n",
      "s.xml");
  EXPECT_EQ(s.roles.pelvis, "pelvis");
  EXPECT_EQ(s.roles.pelvisLoc.line, 4);
  EXPECT_EQ(s.roles.driven, (std::vector<std::string>{"hip_flexion_r", "knee_angle_r"}));
  ASSERT_EQ(s.roles.panels.size(), 2u);
  EXPECT_EQ(s.roles.panels[1].label, "SOL");
  EXPECT_EQ(s.roles.panelLocs[1].line, 7);
  const std::string e = test::inputErrorOf(
      [] { parseStudy("<GaitStudy>\n<planner type=\"eipm\"/>\n<roles>\n<panel>soleus_r</panel>\n</roles>\n</GaitStudy>\n", "s.xml"); });
  EXPECT_NE(e.find("s.xml:4: <panel>: <panel> has no label attribute"), std::string::npos) << e;
}

// The resting pose moves only defaults on a range end: none of the bundled model's (its gaits
// stay bit-identical), Rajagopal's knees, elbows and forearms (default 0 in [0, ...]).
TEST(GaitRoles, RestingPoseMovesDefaultsOffTheirRangeEnds) {
  const auto model = bundled();
  EXPECT_EQ(restingPose(*model), model->defaultCoordinates());
}

TEST(GaitRoles, RestingPoseOfRajagopal2016) {
  GAITAPP_REQUIRE_SHARED(path, "reference/opensim-models/models/Rajagopal2016.osim");
  const auto model = loadModel(path, test::builtinRegistry());
  const Eigen::VectorXd q = restingPose(*model), q0 = model->defaultCoordinates();
  int moved = 0;
  for (int i = 0; i < model->ncoord(); ++i) {
    const CoordinateInfo& c = model->coordinates()[i];
    EXPECT_GT(q[i], c.rangeMin) << c.name;
    EXPECT_LT(q[i], c.rangeMax) << c.name;
    if (q[i] != q0[i]) {
      ++moved;
      EXPECT_EQ(q0[i], c.rangeMin) << c.name;
      EXPECT_EQ(q[i], c.rangeMin + kRestMargin) << c.name;
    }
  }
  EXPECT_EQ(moved, 6);  // knee_angle, elbow_flex, pro_sup, both sides
}

}  // namespace
}  // namespace gaitapp
