// Fuzz target: the study reader and every check `gaitapp STUDY.xml` makes before it computes,
// against a fixed small model (the pendulum fixture: one muscle 'flexor', no feet): the
// planner from the study's settings and bounds (including planning the initial p), the
// weakness patterns, the objectives with their weights and muscle patterns, the optimizer
// options and the pipeline settings. Model files and plugin libraries the study names are
// resolved but never loaded.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_study_checks.h"
#include "tests/fuzz/fuzz_support.h"

// Half of the mutations put NaN, infinities, 1e308, denormals or hex floats into a number.
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
  return gaitapp::fuzz::mutateNumbers(data, size, maxSize, seed);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitapp;
  static const fuzz::StudyFixture f("study");
  static const std::string studyPath = (f.dir / "study.xml").string();
  fuzz::runGuarded([&] { fuzz::checkStudy(f, parseStudy(fuzz::text(data, size), studyPath)); });
  return 0;
}
