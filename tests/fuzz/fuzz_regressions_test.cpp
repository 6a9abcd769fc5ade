// Replays the inputs the fuzzers found (tests/fuzz/regressions/<target>/) in the normal test
// build: each must be read (or rejected with InputError / NumericalError) without crashing.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/registry.h"
#include "core/io/actuator_set.h"
#include "core/io/table.h"
#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/model/osim_reader.h"
#include "core/muscle/muscle_paths.h"
#include "test_support.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

// The saved inputs of one fuzz target; a missing or empty folder fails the test that replays
// it (a replay of nothing would pass without checking anything).
std::vector<std::string> inputs(const std::string& target) {
  std::vector<std::string> out;
  fs::path dir = fs::path(test::sourceDir()) / "tests" / "fuzz" / "regressions" / target;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  if (out.empty()) ADD_FAILURE() << dir << " holds no inputs to replay";
  return out;
}

// Runs f; only the two expected error types may escape it.
template <class F>
void expectNoCrash(const std::string& path, F f) {
  try {
    f(test::slurp(path));
  } catch (const InputError& e) {
    // The builder's backstop for escaped SimTK exceptions means a validation is missing.
    EXPECT_NE(e.message().rfind("Simbody rejected this element: ", 0), 0u) << path << ": " << e.what();
  } catch (const NumericalError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": unexpected " << typeid(e).name() << ": " << e.what();
  }
}

TEST(FuzzRegressions, Storage) {
  for (const auto& p : inputs("fuzz_storage"))
    for (bool tsv : {false, true})
      expectNoCrash(p, [&](const std::string& text) {
        Table t = tsv ? parseTsv(text, p, true) : parseStorage(text, p);
        if (t.nrow() == 0) return;
        Eigen::VectorXd out(t.ncol());
        interpolateLinear(t, t.time[0], out);
        interpolateCubic(t, naturalCubicSecondDerivs(t), t.time[0], out);
      });
}

TEST(FuzzRegressions, Osim) {
  for (const auto& p : inputs("fuzz_osim"))
    expectNoCrash(p, [&](const std::string& text) {
      auto model = Model::build(readOsimText(text, p), test::builtinRegistry());
      ModelData md(*model);
      setCoordinatesAndSpeeds(*model, md, model->defaultCoordinates(), Eigen::VectorXd::Zero(model->ncoord()));
      PathData pd(*model);
      computeMusclePaths(*model, md, pd);
    });
}

TEST(FuzzRegressions, ActuatorSet) {
  for (const auto& p : inputs("fuzz_actuator_set"))
    expectNoCrash(p, [&](const std::string& text) { parseActuatorSet(text, p); });
}

}  // namespace
}  // namespace gaitapp
