// The bad-study corpus (tests/bad_inputs/studies, made by tools/make_bad_studies.py): every
// study, run by `gaitapp STUDY.xml` from a folder of its own, must stop before any
// computation with exit status 2, one line naming the file, the line and the problem, and
// leave no output (the folder holds only the study afterwards).
#include <filesystem>
#include <set>

#include "bad_inputs/bad_input_corpus.h"
#include "core/common/registry.h"
#include "core/io/atomic_file.h"
#include "core/model/model.h"
#include "core/optimize/composite_objective.h"
#include "core/optimize/outer_optimizer.h"
#include "core/study/weakness.h"
#include "core/study/study_compile.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

const std::string kCorpus = test::sourceDir() + "/tests/bad_inputs/studies";

class BadStudyInput : public ::testing::TestWithParam<test::BadInputCase> {};

TEST_P(BadStudyInput, FailsWithOneLocatedLineStatus2AndNoOutput) {
  const test::BadInputCase& c = GetParam();
  const std::string dir = test::tempDir("bad_study");
  const std::string study = dir + "/" + c.file;
  fs::copy_file(c.path, study);
  const test::RunResult r = test::runGaitapp({study, "--no-report"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find(study + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.location + ":"), std::string::npos) << "expected " << c.location << " in: " << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << "expected '" << c.fragment << "' in: " << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "message is not one line: " << r.err;
  EXPECT_EQ(r.out, "") << "the study ran: " << r.out;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != c.file) left.push_back(e.path().filename().string());
  EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadStudyInput, ::testing::ValuesIn(test::readBadInputCases("studies")),
                         [](const auto& info) { return test::caseName(info.param.file); });

// Every .xml in the corpus has an expectation, and the corpus covers the study's sections.
TEST(BadStudyCorpus, EveryFileHasAnExpectation) {
  std::set<std::string> listed;
  for (const auto& c : test::readBadInputCases("studies")) listed.insert(c.file);
  int n = 0;
  for (const auto& e : fs::directory_iterator(kCorpus)) {
    if (e.path().extension() != ".xml") continue;
    ++n;
    EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path();
  }
  EXPECT_GE(n, 30);
  EXPECT_EQ(n, static_cast<int>(listed.size()));
}

// The study the cases derive from passes every check `gaitapp STUDY.xml` makes before it
// computes (so each bad file fails for its one change).
TEST(BadStudyCorpus, BaseStudyPassesEveryCheck) {
  const Registry& registry = test::builtinRegistry();
  StudySpec study = readStudy(kCorpus + "/base/study.xml");
  EXPECT_EQ(study.outputDir, kCorpus + "/base/out");
  EXPECT_EQ(study.outputLoc.line, 3);
  ASSERT_TRUE(study.optimize);
  const std::unique_ptr<const Study> compiled = compileStudy(study, registry);
  EXPECT_EQ(compiled->planner->parameters().size(), 6u);
  EXPECT_EQ(compiled->weakness.muscles.size(), 6u);  // glut_med1..3 on both sides
  ASSERT_TRUE(compiled->optimizes());
  EXPECT_EQ(compiled->objective->nterm(), 2);
  EXPECT_EQ(compiled->outer.maxIterations, 25);
}

}  // namespace
}  // namespace gaitapp
