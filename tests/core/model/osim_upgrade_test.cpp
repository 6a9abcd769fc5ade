// OpenSim 3.0 documents (core/model/osim_upgrade.h) and UniversalJoint: a 3.0 version of the
// pendulum fixture builds the same model as the 4.0 file, and every model of
// ../shared/reference/opensim-models loads (skipped without it).
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/model/osim_reader.h"
#include "core/muscle/muscle_paths.h"
#include "one_coordinate_path.h"
#include "test_support.h"

namespace gaitapp {
namespace {


// The pendulum fixture (tests/data/fixtures/pendulum.osim) written as OpenSim 3.0 would.
const char* kPendulum30 = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="30000">
  <Model name="pendulum">
    <gravity>0 -9.80665 0</gravity>
    <BodySet>
      <objects>
        <Body name="ground">
          <mass>0</mass>
          <mass_center>0 0 0</mass_center>
          <inertia_xx>0</inertia_xx><inertia_yy>0</inertia_yy><inertia_zz>0</inertia_zz>
          <inertia_xy>0</inertia_xy><inertia_xz>0</inertia_xz><inertia_yz>0</inertia_yz>
          <Joint />
          <WrapObjectSet><objects /></WrapObjectSet>
        </Body>
        <Body name="bob">
          <mass>2</mass>
          <mass_center>0 -0.5 0</mass_center>
          <inertia_xx>0.05</inertia_xx><inertia_yy>0.01</inertia_yy><inertia_zz>0.05</inertia_zz>
          <inertia_xy>0</inertia_xy><inertia_xz>0</inertia_xz><inertia_yz>0</inertia_yz>
          <Joint>
            <PinJoint name="pivot">
              <parent_body>ground</parent_body>
              <location_in_parent>0 1 0</location_in_parent>
              <orientation_in_parent>0 0 0</orientation_in_parent>
              <location>0 0 0</location>
              <orientation>0 0 0</orientation>
              <CoordinateSet>
                <objects>
                  <Coordinate name="theta">
                    <motion_type>rotational</motion_type>
                    <default_value>0</default_value>
                    <range>-1.5 1.5</range>
                    <clamped>true</clamped>
                    <locked>false</locked>
                  </Coordinate>
                </objects>
              </CoordinateSet>
              <reverse>false</reverse>
            </PinJoint>
          </Joint>
        </Body>
      </objects>
    </BodySet>
    <ForceSet>
      <objects>
        <Thelen2003Muscle name="flexor">
          <isDisabled>false</isDisabled>
          <GeometryPath>
            <PathPointSet>
              <objects>
                <PathPoint name="flexor-P1"><location>0.1 0.9 0</location><body>ground</body></PathPoint>
                <PathPoint name="flexor-P2"><location>0.05 -0.3 0</location><body>bob</body></PathPoint>
              </objects>
            </PathPointSet>
            <PathWrapSet><objects /></PathWrapSet>
          </GeometryPath>
          <max_isometric_force>500</max_isometric_force>
          <optimal_fiber_length>0.1</optimal_fiber_length>
          <tendon_slack_length>0.2</tendon_slack_length>
          <pennation_angle_at_optimal>0.1</pennation_angle_at_optimal>
          <max_contraction_velocity>10</max_contraction_velocity>
        </Thelen2003Muscle>
      </objects>
    </ForceSet>
  </Model>
</OpenSimDocument>
)";


TEST(OsimUpgrade, OpenSim30PendulumEqualsThe40File) {
  auto m30 = Model::build(readOsimText(kPendulum30, "pendulum30.osim"), test::builtinRegistry());
  auto m40 = loadModel(test::dataPath("fixtures/pendulum.osim"), test::builtinRegistry());
  ASSERT_EQ(m30->ncoord(), 1);
  EXPECT_TRUE(m30->coordinates()[0].clamped);
  for (double q : {-0.7, 0.0, 0.4}) {
    const test::PathAt a = test::onePathAt(*m30, q), b = test::onePathAt(*m40, q);
    EXPECT_EQ(a.length, b.length);
    EXPECT_EQ(a.momentArm, b.momentArm);
    EXPECT_EQ(m30->totalMass(), m40->totalMass());
  }
}

TEST(OsimUpgrade, DisabledMuscleIsNotApplied) {
  std::string t = kPendulum30;
  t.replace(t.find("<isDisabled>false</isDisabled>"), 30, "<isDisabled>true</isDisabled>");
  auto m = Model::build(readOsimText(t, "pendulum30.osim"), test::builtinRegistry());
  EXPECT_FALSE(m->muscles()[0].appliesForce);
}

TEST(OsimUpgrade, ReversedJointIsAnInputError) {
  std::string t = kPendulum30;
  t.replace(t.find("<reverse>false</reverse>"), 24, "<reverse>true</reverse>");
  try {
    readOsimText(t, "pendulum30.osim");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reversed"), std::string::npos) << e.what();
  }
}

struct Expect {
  const char* file;
  int ncoord, nmuscle;
};

TEST(OpenSimModels, EveryReferenceModelLoads) {
  GAITAPP_REQUIRE_SHARED(dir, "reference/opensim-models/models");
  const Expect models[] = {{"Rajagopal2016.osim", 39, 80},
                           {"RajagopalLaiUhlrich2023.osim", 39, 80},
                           {"Rajagopal2015.osim", 39, 80},
                           {"FullBodyModel_Hamner2010_v2_0.osim", 37, 92},
                           {"gait2354_simbody.osim", 23, 54},
                           {"gait10dof18musc.osim", 10, 18},
                           {"Falisse_et_al_2022.osim", 31, 92}};
  for (const Expect& e : models) {
    const std::string path = dir + "/" + e.file;
    std::unique_ptr<Model> m;
    ASSERT_NO_THROW(m = loadModel(path, test::builtinRegistry())) << e.file;
    std::printf("%s: %d coordinates, %d muscles, %zu wrap objects, %zu other forces, %.4f kg\n", e.file, m->ncoord(),
                m->nmuscle(), m->wrapObjects().size(), m->otherForces().size(), m->totalMass());
    EXPECT_EQ(m->ncoord(), e.ncoord) << e.file;
    EXPECT_EQ(m->nmuscle(), e.nmuscle) << e.file;
  }
}

}  // namespace
}  // namespace gaitapp
