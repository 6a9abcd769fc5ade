// Bad-input corpora of the IO readers (tests/bad_inputs/{tables,external_loads,actuators}):
// every file must fail with one InputError naming the file, the line and the problem.
#include <filesystem>
#include <functional>

#include "bad_inputs/bad_input_corpus.h"
#include "core/io/actuator_set.h"
#include "core/io/external_loads.h"
#include "core/io/table.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

void expectLocatedError(const test::BadInputCase& c, const std::function<void()>& read) {
  try {
    read();
    FAIL() << c.file << " was read without error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(c.location + ":"), std::string::npos) << "expected " << c.location << " in: " << what;
    EXPECT_NE(what.find(c.fragment), std::string::npos) << "expected '" << c.fragment << "' in: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
  }
}

// Number of files in a corpus folder with the given extensions (expected.tsv excluded).
int countFiles(const std::string& corpus, const std::vector<std::string>& exts) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(test::sourceDir() + "/tests/bad_inputs/" + corpus))
    for (const auto& x : exts) n += e.path().extension() == x && e.path().filename() != "expected.tsv";
  return n;
}

class BadTable : public ::testing::TestWithParam<test::BadInputCase> {};
TEST_P(BadTable, ThrowsLocatedInputError) {
  const test::BadInputCase& c = GetParam();
  const bool tsv = fs::path(c.path).extension() == ".tsv";
  expectLocatedError(c, [&] { tsv ? (void)readTsv(c.path, true) : (void)readStorage(c.path); });
}
INSTANTIATE_TEST_SUITE_P(Corpus, BadTable, ::testing::ValuesIn(test::readBadInputCases("tables")),
                         [](const auto& info) { return test::caseName(info.param.file); });

class BadExternalLoads : public ::testing::TestWithParam<test::BadInputCase> {};
TEST_P(BadExternalLoads, ThrowsLocatedInputError) {
  const test::BadInputCase& c = GetParam();
  expectLocatedError(c, [&] { readExternalLoads(c.path); });
}
INSTANTIATE_TEST_SUITE_P(Corpus, BadExternalLoads, ::testing::ValuesIn(test::readBadInputCases("external_loads")),
                         [](const auto& info) { return test::caseName(info.param.file); });

class BadActuatorSet : public ::testing::TestWithParam<test::BadInputCase> {};
TEST_P(BadActuatorSet, ThrowsLocatedInputError) {
  const test::BadInputCase& c = GetParam();
  expectLocatedError(c, [&] { readActuatorSet(c.path); });
}
INSTANTIATE_TEST_SUITE_P(Corpus, BadActuatorSet, ::testing::ValuesIn(test::readBadInputCases("actuators")),
                         [](const auto& info) { return test::caseName(info.param.file); });

// Each corpus lists every file it holds (data files referenced by the XML excepted).
TEST(BadIoCorpus, EveryFileHasAnExpectation) {
  // A corpus that lost its expectations would replay nothing and pass.
  EXPECT_GE(test::readBadInputCases("tables").size(), 5u);
  EXPECT_GE(test::readBadInputCases("external_loads").size(), 5u);
  EXPECT_GE(test::readBadInputCases("actuators").size(), 5u);
  EXPECT_EQ(countFiles("tables", {".sto", ".mot", ".tsv"}), static_cast<int>(test::readBadInputCases("tables").size()));
  EXPECT_EQ(countFiles("external_loads", {".xml"}),
            static_cast<int>(test::readBadInputCases("external_loads").size()));
  EXPECT_EQ(countFiles("actuators", {".xml"}), static_cast<int>(test::readBadInputCases("actuators").size()));
}

// The shared data file of the external-loads corpus is itself valid, so the XML is at fault.
TEST(BadIoCorpus, ExternalLoadsDataFileIsValid) {
  Table t = readStorage(test::sourceDir() + "/tests/bad_inputs/external_loads/grf.mot");
  EXPECT_EQ(t.nrow(), 3);
  EXPECT_EQ(t.ncol(), 6);
}

}  // namespace
}  // namespace gaitapp
