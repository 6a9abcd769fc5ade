// The bad-command corpus (tests/bad_inputs/commands, made by tools/make_bad_commands.py):
// hostile inputs to every command (zero-row tables, a first column that is not time, values
// that overflow, model paths that are no file, options out of range, output folders that
// escape). Each case runs from a copy of the corpus folder and must end with its exit status
// (2 bad input, 3 numerical failure), one line naming the location and the problem, no NaN
// or infinity in any file it wrote, and no debris: a failed run writes nothing at all.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "bad_inputs/bad_input_corpus.h"
#include "core/study/study_spec.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;

const std::string kCorpus = test::sourceDir() + "/tests/bad_inputs/commands";

struct CommandCase {
  std::string name, args, location, fragment;
  int exit = 0;
};

std::vector<CommandCase> readCases() {
  std::vector<CommandCase> out;
  std::ifstream in(kCorpus + "/cases.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    CommandCase c;
    std::string code;
    std::getline(is, c.name, '\t');
    std::getline(is, code, '\t');
    std::getline(is, c.args, '\t');
    std::getline(is, c.location, '\t');
    std::getline(is, c.fragment);
    c.exit = std::stoi(code);
    out.push_back(c);
  }
  return out;
}

std::vector<std::string> split(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

std::set<std::string> tree(const std::string& dir) {
  std::set<std::string> out;
  // increment(ec): the symlink loop would make ++ throw.
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    out.insert(it->path().lexically_relative(dir).string());
  return out;
}

// NaN and infinity as a C/C++/JSON writer prints them, as whole words.
bool holdsNonFinite(const std::string& text) {
  static const std::regex bad(R"((^|[^A-Za-z_])[-+]?(nan|inf|infinity|null)([^A-Za-z_]|$))", std::regex::icase);
  return std::regex_search(text, bad);
}

// What git cannot hold: a FIFO and a symlink loop, made in the copy.
void makeSpecialFiles(const std::string& dir) {
  ASSERT_EQ(mkfifo((dir + "/fifo.osim").c_str(), 0644), 0);
  fs::create_symlink("loop.osim", dir + "/loop.osim");
}

void PrintTo(const CommandCase& c, std::ostream* os) { *os << c.name; }

class BadCommandInput : public ::testing::TestWithParam<CommandCase> {};

TEST_P(BadCommandInput, FailsWithItsStatusOneLineAndNoOutput) {
  const CommandCase& c = GetParam();
  const std::string dir = test::tempDir("bad_command") + "/case";
  fs::copy(kCorpus, dir, fs::copy_options::recursive);
  makeSpecialFiles(dir);
  const std::set<std::string> before = tree(dir);
  std::vector<std::string> args;
  for (std::string a : split(c.args)) {
    a = std::regex_replace(a, std::regex(R"(\{D\})"), dir);
    a = std::regex_replace(a, std::regex(R"(\{M\})"), bundledModelPath());
    args.push_back(a);
  }
  const test::RunResult r = test::runGaitapp(args);
  EXPECT_EQ(r.exitCode, c.exit) << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << "expected '" << c.fragment << "' in: " << r.err;
  if (c.location != "-") {
    EXPECT_NE(r.err.find(dir + "/" + c.location + ":"), std::string::npos) << "expected " << c.location << " in: " << r.err;
  }
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  // Every file the run wrote is free of NaN and infinity; a failed run writes none.
  std::vector<std::string> wrote;
  for (const auto& f : tree(dir)) {
    if (before.count(f)) continue;
    wrote.push_back(f);
    std::error_code ec;
    if (fs::symlink_status(dir + "/" + f, ec).type() == fs::file_type::regular) {
      EXPECT_FALSE(holdsNonFinite(test::slurp(dir + "/" + f))) << f;
    }
  }
  EXPECT_TRUE(wrote.empty()) << "left behind: " << wrote.front();
  // The escaping study name must not have reached above the case folder.
  EXPECT_FALSE(fs::exists(fs::path(dir).parent_path().parent_path() / "escaped"));
  fs::remove_all(fs::path(dir).parent_path());
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadCommandInput, ::testing::ValuesIn(readCases()),
                         [](const auto& info) { return test::caseName(info.param.name); });

TEST(BadCommandCorpus, TheNonFiniteScanFindsWhatWritersPrint) {
  for (const char* t : {"1\tnan\n", "x -nan y", "inf", "\t-inf\n", "{\"a\": null}", "Infinity", "1\tNaN"})
    EXPECT_TRUE(holdsNonFinite(t)) << t;
  for (const char* t : {"1\t2.5e-3\n", "information", "inflexor", "nano_muscle", "pelvis_tilt\t0\n"})
    EXPECT_FALSE(holdsNonFinite(t)) << t;
}

TEST(BadCommandCorpus, EveryClassHasCases) {
  const auto cases = readCases();
  EXPECT_GE(cases.size(), 15u);
  int numerical = 0;
  for (const auto& c : cases) numerical += c.exit == 3;
  EXPECT_GE(numerical, 3);
}

}  // namespace
}  // namespace gaitapp
