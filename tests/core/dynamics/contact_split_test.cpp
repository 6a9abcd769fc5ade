// The ground-force split between the feet (core/dynamics/contact_split), on the default
// normal gait: every foot pushes (vertical force >= 0) through a centre of pressure inside the
// corners that touch the ground, a swing foot carries nothing, and in the toe-tip roll both
// tip corners stay on the ground (the tip line is the roll line of FootTrajectory).
#include <algorithm>
#include <cstdio>

#include "core/dynamics/contact_split.h"
#include "core/gait/gait_pipeline.h"
#include "core/model/model_data.h"
#include "core/study/study_compile.h"
#include "example_study.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct ContactSplitTest : ::testing::Test {
  static void SetUpTestSuite() {
    const test::ExampleStudy& e = test::exampleStudy("normal_gait");
    model = e.model.get();
    settings = new PipelineSettings(makePipelineSettings(e.study, {}));
    GaitPipeline pipeline(*model, *e.planner, *settings);
    PipelineWorkspace ws(pipeline);
    result = new GaitResult(pipeline.evaluate(e.p0, ws));
  }
  // Ground positions of one foot's corners at frame k.
  static std::array<Eigen::Vector3d, FootContact::kCorners> corners(const FootContact& f, int k) {
    ModelData d(*model);
    setCoordinates(*model, d, result->motion.q.row(k).transpose());
    std::array<Eigen::Vector3d, FootContact::kCorners> out;
    for (int c = 0; c < FootContact::kCorners; ++c) {
      const auto& mb = model->matter().getMobilizedBody(model->bodies()[f.corners[c].body].mobod);
      const SimTK::Vec3 g = mb.findStationLocationInGround(d.state, SimTK::Vec3(f.corners[c].point.x(), f.corners[c].point.y(), f.corners[c].point.z()));
      out[c] = Eigen::Vector3d(g[0], g[1], g[2]);
    }
    return out;
  }
  static const Model* model;
  static PipelineSettings* settings;
  static GaitResult* result;
};
const Model* ContactSplitTest::model = nullptr;
PipelineSettings* ContactSplitTest::settings = nullptr;
GaitResult* ContactSplitTest::result = nullptr;

TEST_F(ContactSplitTest, FeetPushThroughACentreOfPressureUnderTheirTouchingCorners) {
  const auto feet = defaultFootContacts(*model, settings->footHalfWidth);
  const double h = settings->contact.contactHeight;
  int loaded = 0;
  for (int k = 0; k < result->motion.q.rows(); ++k) {
    for (int s = 0; s < 2; ++s) {
      const FootLoads& l = result->feet[s];
      EXPECT_GE(l.force(k, 1), -1e-9) << "frame " << k << " foot " << s;
      if (!result->stance[k][s]) {
        EXPECT_EQ(l.force.row(k).norm(), 0.0) << "swing foot loaded at frame " << k;
        continue;
      }
      if (l.force(k, 1) < 1.0) continue;
      ++loaded;
      // The COP lies in the box of the corners within the contact band (a convex combination).
      const auto c = corners(feet[s], k);
      double lowest = 1e9;
      for (const auto& p : c) lowest = std::min(lowest, p.y());
      double xmin = 1e9, xmax = -1e9, zmin = 1e9, zmax = -1e9;
      for (const auto& p : c)
        if (p.y() <= std::max(lowest, 0.0) + h) {
          xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
          zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
        }
      EXPECT_GE(l.cop(k, 0), xmin - 1e-6) << "frame " << k;
      EXPECT_LE(l.cop(k, 0), xmax + 1e-6) << "frame " << k;
      EXPECT_GE(l.cop(k, 2), zmin - 1e-6) << "frame " << k;
      EXPECT_LE(l.cop(k, 2), zmax + 1e-6) << "frame " << k;
    }
  }
  EXPECT_GT(loaded, result->motion.q.rows());  // both feet loaded in double support
}

// The split is continuous through the contact events (docs/gait_pipeline.md, "Continuous
// split"): each foot's vertical force changes by at most a quarter of the body weight from one
// 10 ms frame to the next (before session 7: 0.44 body weights, 323 N, at toe off, where the
// trailing foot dropped its load in one frame), and the leading foot takes its load from
// (nearly) zero at its contact.
TEST_F(ContactSplitTest, NoFootLoadJumpsAtTheContactEvents) {
  const double weight = model->totalMass() * 9.80665;
  const int nf = static_cast<int>(result->motion.q.rows());
  double worst = 0;
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k + 1 < nf; ++k) {
      const double d = std::abs(result->feet[s].force(k + 1, 1) - result->feet[s].force(k, 1));
      worst = std::max(worst, d / weight);
      // The first frame of a stance: the foot has just touched down.
      if (!result->stance[k][s] && result->stance[k + 1][s]) {
        EXPECT_LT(result->feet[s].force(k + 1, 1), 0.2 * weight) << "foot " << s << " at frame " << k + 1;
      }
    }
  std::printf("largest per-frame change of a foot's vertical force: %.3f body weights\n", worst);
  EXPECT_LT(worst, 0.25);
}

// In the toe-tip roll (heel and ball corners up, the foot on its tip) both tip corners are on
// the ground: the contact's tip line is FootTrajectory's roll line (ground z through the
// tip). With the tip corners along the oblique mtp axis instead, one of them rose 1-2 cm.
TEST_F(ContactSplitTest, BothTipCornersStayDownInTheToeTipRoll) {
  const auto feet = defaultFootContacts(*model, settings->footHalfWidth);
  int rolling = 0;
  for (int k = 0; k < result->motion.q.rows(); ++k)
    for (int s = 0; s < 2; ++s) {
      if (!result->stance[k][s]) continue;
      const auto c = corners(feet[s], k);
      const double tip = std::min(c[4].y(), c[5].y()), ball = std::min(c[2].y(), c[3].y());
      if (ball - tip < 0.005) continue;  // not (yet) rolling on the tip
      ++rolling;
      EXPECT_NEAR(c[4].y(), c[5].y(), 1e-3) << "frame " << k << " foot " << s;
    }
  EXPECT_GE(rolling, 4);
}

}  // namespace
}  // namespace gaitapp
