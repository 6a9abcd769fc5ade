// Fuzz target: the sweep reader, the expansion of its axes into study files, and every check
// `gaitapp STUDY.xml` makes on each expanded study before it computes (as fuzz_study: the
// planner from the study's settings and bounds, planning the initial p, the weakness, the
// objectives, the optimizer options, the pipeline settings), against the pendulum fixture.
// The fuzzed sweep "lives" in a temporary folder beside a fixed, valid base study (base.xml,
// a copy of the fuzz_study seed pendulum_weaken.xml, the seeds' <study>); its numbers are mutated into NaN, infinities, 1e308, denormals and hex
// floats half of the time (fuzz_support.h). No study is run and no model file is loaded.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "core/sweep/sweep_expand.h"
#include "core/sweep/sweep_spec.h"
#include "tests/fuzz/fuzz_study_checks.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

// The study fixture plus the fixed base study the fuzzed sweeps name.
struct SweepFixture : gaitapp::fuzz::StudyFixture {
  std::string sweepPath;  // where the fuzzed sweep "lives", beside base.xml
  SweepFixture() : StudyFixture("sweep") {
    namespace fs = std::filesystem;
    fs::copy_file(GAITAPP_FUZZ_SWEEP_BASE, dir / "base.xml", fs::copy_options::overwrite_existing);
    sweepPath = (dir / "sweep.xml").string();
  }
};

}  // namespace

// Half of the mutations put NaN, infinities, 1e308, denormals or hex floats into a number.
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
  return gaitapp::fuzz::mutateNumbers(data, size, maxSize, seed);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitapp;
  static const SweepFixture f;
  fuzz::runGuarded([&] {
    const SweepSpec spec = parseSweep(fuzz::text(data, size), f.sweepPath);
    const std::vector<SweepStudy> studies = expandSweep(spec);
    // The first few expanded studies through the study checks (a product can be large).
    for (size_t i = 0; i < studies.size() && i < 4; ++i) fuzz::checkStudy(f, parseStudy(studies[i].studyXml, f.sweepPath));
  });
  return 0;
}
