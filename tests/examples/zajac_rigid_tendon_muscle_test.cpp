// The example plugin examples/plugins/zajac_rigid_tendon_muscle.cpp, loaded through the
// plugin loader: its curves have Zajac's (1989) landmarks, and the forces it computes on
// a model whose muscles use its element match the documented curves re-derived here.
#include <cmath>
#include <filesystem>

#include "core/model/model.h"
#include "core/muscle/muscle_paths.h"
#include "core/objective/objective.h"
#include "core/plugin/plugin_loader.h"
#include "examples/zajac_plugin_support.h"
#include "plugins/builtin/register_builtins.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

constexpr const char* kElement = "ZajacRigidTendonMuscle";

Registry loadedRegistry() {
  Registry r;
  registerBuiltins(r);
  loadPlugin(r, test::zajacPluginPath());
  return r;
}

// A muscle of the plugin with the given properties (no path needed for the curves).
std::unique_ptr<MuscleModel> makeMuscle(const Registry& r,
                                        const std::map<std::string, std::string>& props) {
  ForceSpec spec;
  spec.type = kElement;
  spec.name = "m";
  spec.loc = {"inline.osim", 7, kElement};
  spec.properties.loc = spec.loc;
  int line = 8;
  for (const auto& [k, v] : props) spec.properties.values[k] = {v, line++};
  return r.muscles.create(kElement, spec.loc, spec);
}

// Zajac's curves re-derived from the documented forms (written independently of the
// plugin: roots form of the parabola, Hill's equation solved for F, asymptote form).
struct ZajacReference {
  double F0, l0, lTs, alpha0, vmax, k = 0.25, flen = 1.8;
  double fl(double x) const { return std::max(0.0, (x - 0.5) * (1.5 - x) / 0.25); }
  double fp(double x) const { return x > 1 ? std::expm1(10 * (x - 1)) / std::expm1(5.0) : 0; }
  double fv(double v) const {
    if (v < -1) return 0;
    if (v <= 0) return (1 + k) * k / (-v + k) - k;  // (F + a)(V + b) = (F0 + a) b
    const double c = (flen - 1) * k / (k + 1);     // slope (1 + k)/k at v = 0
    return flen - (flen - 1) * c / (v + c);
  }
};

TEST(ZajacExamplePlugin, RegistersWithLibraryPathAsOrigin) {
  const Registry r = loadedRegistry();
  const PluginInfo& info = r.muscles.info(kElement);
  EXPECT_EQ(info.origin, std::filesystem::canonical(test::zajacPluginPath()).string());
  EXPECT_EQ(r.muscles.info("Thelen2003Muscle").origin, "builtin");
  ASSERT_EQ(info.params.size(), 14u);
  for (const auto& p : info.params) {
    EXPECT_FALSE(p.meaning.empty()) << p.name;
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_FALSE(p.defaultValue.empty()) << p.name;
    EXPECT_LT(p.min, p.max) << p.name;
  }
}

TEST(ZajacExamplePlugin, CurvesHaveZajacLandmarks) {
  const Registry r = loadedRegistry();
  const double F0 = 1000, l0 = 0.1, lTs = 0.2, vmax = 10;
  auto m = makeMuscle(r, {{"max_isometric_force", "1000"}, {"optimal_fiber_length", "0.1"},
                          {"tendon_slack_length", "0.2"}, {"max_contraction_velocity", "10"}});
  // No pennation: lMT = lTs + x l0 puts the fiber at x, vMT = v vmax l0 at v.
  auto at = [&](double x, double v) { return m->rigidTendonForce(lTs + x * l0, v * vmax * l0); };
  EXPECT_NEAR(at(1, 0).activeMax, F0, 1e-9);
  EXPECT_NEAR(at(0.5, 0).activeMax, 0, 1e-9);
  EXPECT_NEAR(at(1.5, 0).activeMax, 0, 1e-9);
  EXPECT_NEAR(at(1.2, 0).activeMax, F0 * (1 - 0.16), 1e-9);
  EXPECT_NEAR(at(1, 0).passive, 0, 1e-12);
  EXPECT_NEAR(at(1.5, 0).passive, F0, 1e-9);  // passive force reaches F0 at 1.5 l0
  EXPECT_NEAR(at(1, -1).activeMax, 0, 1e-9);  // no force at vmax
  EXPECT_NEAR(at(1, 1e4).activeMax, 1.8 * F0, 1e-3 * F0);
  // Hill's equation (F + a)(V + b) = (F0 + a) b at a shortening speed V = 0.3 vmax l0.
  const double a = 0.25 * F0, b = 0.25 * vmax * l0, V = 0.3 * vmax * l0;
  EXPECT_NEAR((at(1, -0.3).activeMax + a) * (V + b), (F0 + a) * b, 1e-9);
  // Force-velocity is continuous in value and slope at v = 0.
  const double h = 1e-7;
  const double sL = (at(1, h).activeMax - F0) / h, sS = (F0 - at(1, -h).activeMax) / h;
  EXPECT_NEAR(sL, sS, 1e-3 * sS);
}

TEST(ZajacExamplePlugin, FixtureModelForcesMatchZajacCurves) {
  const Registry r = loadedRegistry();
  auto model = loadModel(test::dataPath("plugins/zajac_pendulum.osim"), r);
  ASSERT_EQ(model->nmuscle(), 3);
  ModelData data(*model);
  PathData paths(*model);
  test::MaxError maxErr;
  int zeroActive = 0, passive = 0, shortening = 0, lengthening = 0, samples = 0;
  for (int i = 0; i <= 40; ++i)
    for (double qdot : {-3.0, 0.0, 0.5, 3.0}) {
      Eigen::VectorXd q(1), u(1);
      q << -1.2 + 2.4 * i / 40;
      u << qdot;
      setCoordinatesAndSpeeds(*model, data, q, u);
      computeMusclePaths(*model, data, paths);
      for (int k = 0; k < model->nmuscle(); ++k) {
        const MuscleInfo& mi = model->muscles()[k];
        const RigidTendonForce f = mi.model->rigidTendonForce(paths.length(k), paths.speed(k));
        ASSERT_TRUE(std::isfinite(f.activeMax) && std::isfinite(f.passive)) << mi.name;
        if (mi.type != kElement) continue;
        // The reference: rigid tendon, constant fiber thickness, then the curves.
        const HillParameters& h = mi.model->params();
        ZajacReference ref{h.maxIsometricForce, h.optimalFiberLength, h.tendonSlackLength,
                           h.pennationAngleAtOptimal, h.maxContractionVelocity};
        if (mi.name == "hip_extensor") ref.k = 0.3, ref.flen = 1.5;
        const double along = std::max(0.0, paths.length(k) - ref.lTs);
        const double lM = std::sqrt(along * along + std::pow(ref.l0 * std::sin(ref.alpha0), 2));
        const double cosA = along / lM;
        const double x = lM / ref.l0, v = paths.speed(k) * cosA / (ref.vmax * ref.l0);
        const double active = ref.F0 * cosA * ref.fl(x) * ref.fv(v);
        const double pas = ref.F0 * cosA * ref.fp(x);
        const auto where = [&] { return mi.name + " at q " + std::to_string(q[0]); };
        maxErr.add((f.activeMax - active) / ref.F0, where);
        maxErr.add((f.passive - pas) / ref.F0, where);
        maxErr.add(f.fiberLength - lM, where);
        ++samples;
        zeroActive += ref.fl(x) == 0;
        passive += pas > 0.05 * ref.F0;
        shortening += v < -0.05;
        lengthening += v > 0.05;
      }
    }
  EXPECT_TRUE(maxErr.within(1e-12));
  // The sweep covers every branch of the curves.
  EXPECT_EQ(samples, 2 * 41 * 4);
  EXPECT_GT(zeroActive, 0);
  EXPECT_GT(passive, 0);
  EXPECT_GT(shortening, 0);
  EXPECT_GT(lengthening, 0);
  std::printf("[ zajac ] %d samples, max |F - F_ref| / F0 = %.2e\n", samples, maxErr.value());
}

TEST(ZajacExamplePlugin, ModelIsRefusedWithoutThePlugin) {
  try {
    loadModel(test::dataPath("plugins/zajac_pendulum.osim"), test::builtinRegistry());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("zajac_pendulum.osim:"), std::string::npos) << w;
    EXPECT_NE(w.find("unknown muscle model 'ZajacRigidTendonMuscle'"), std::string::npos) << w;
    EXPECT_NE(w.find("Thelen2003Muscle"), std::string::npos) << w;
  }
}

TEST(ZajacExamplePlugin, PennationKeepsFiberThickness) {
  const Registry r = loadedRegistry();
  auto m = makeMuscle(r, {{"optimal_fiber_length", "0.08"}, {"tendon_slack_length", "0.22"},
                          {"pennation_angle_at_optimal", "0.3"}});
  for (double lMT : {0.25, 0.28, 0.31, 0.34}) {
    const RigidTendonForce f = m->rigidTendonForce(lMT, 0);
    const double sinA = std::sqrt(1 - f.cosPennation * f.cosPennation);
    EXPECT_NEAR(f.fiberLength * sinA, 0.08 * std::sin(0.3), 1e-14);
    EXPECT_NEAR(f.fiberLength * f.cosPennation, lMT - 0.22, 1e-14);
  }
}

TEST(ZajacExamplePlugin, RigidTendonRefusesCompliantTendonForce) {
  const Registry r = loadedRegistry();
  auto m = makeMuscle(r, {});
  try {
    m->tendonForce(0.3, 0.1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inline.osim:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rigid tendon"), std::string::npos) << e.what();
  }
}

TEST(ZajacExamplePlugin, BadParameterNamesItsLine) {
  const Registry r = loadedRegistry();
  try {
    makeMuscle(r, {{"optimal_fiber_length", "-0.1"}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inline.osim:8"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("optimal_fiber_length"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitapp

namespace gaitapp {
namespace {

// The example library's objective: the peak force of the weakened muscles (or of one named).
TEST(ZajacExamplePlugin, PeakForceObjectiveTakesTheLargestForce) {
  const Registry r = loadedRegistry();
  ASSERT_TRUE(r.objectives.has("peak_muscle_force"));
  GaitResult g;
  g.muscleNames = {"a", "b", "c"};
  g.muscleForce.resize(3, 3);
  g.muscleForce << 1, 10, 100, 5, 20, 300, 2, 15, 200;
  ObjectiveContext ctx;
  ctx.muscleNames = g.muscleNames;
  ctx.weakenedMuscles = {0, 1};
  PropertyMap none;
  auto weak = r.objectives.create("peak_muscle_force", {}, none);
  weak->bind(ctx);
  EXPECT_EQ(weak->evaluate(g), 20.0);
  PropertyMap one;
  one.values["muscle"] = PropertyValue{"c", 1};
  auto named = r.objectives.create("peak_muscle_force", {}, one);
  named->bind(ctx);
  EXPECT_EQ(named->evaluate(g), 300.0);
  PropertyMap missing;
  missing.values["muscle"] = PropertyValue{"zz", 1};
  auto bad = r.objectives.create("peak_muscle_force", {}, missing);
  ctx.weakenedMuscles.clear();
  EXPECT_THROW(bad->bind(ctx), InputError);
}

}  // namespace
}  // namespace gaitapp
