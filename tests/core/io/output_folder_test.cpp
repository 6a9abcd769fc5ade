#include "core/io/output_folder.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/io/atomic_file.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace gaitapp {
namespace {

const std::vector<std::string> kOwned = {"normal", "summary.json", "report"};

std::set<std::string> entries(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// A PID that no process has: a child that has exited and been reaped.
pid_t deadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

TEST(OutputFolder, CommitReplacesOwnedEntriesAndKeepsOthers) {
  const std::string d = test::tempDir("outfolder") + "/out";
  fs::create_directories(d + "/normal");
  writeTextAtomically(d + "/normal/old.sto", "old\n");
  writeTextAtomically(d + "/summary.json", "{\"old\": 1}\n");
  writeTextAtomically(d + "/report", "an earlier report that this run does not write\n");
  writeTextAtomically(d + "/study.xml", "the user's file\n");
  {
    OutputFolder f(d, kOwned);
    EXPECT_NE(f.path(), d);
    fs::create_directories(f.file("normal"));
    writeTextAtomically(f.file("normal") + "/new.sto", "new\n");
    writeTextAtomically(f.file("summary.json"), "{\"new\": 1}\n");
    // Nothing is visible before the commit.
    EXPECT_EQ(test::slurp(d + "/summary.json"), "{\"old\": 1}\n");
    f.commit();
  }
  EXPECT_EQ(entries(d), (std::set<std::string>{"normal", "summary.json", "study.xml"}));
  EXPECT_EQ(entries(d + "/normal"), std::set<std::string>{"new.sto"});
  EXPECT_EQ(test::slurp(d + "/summary.json"), "{\"new\": 1}\n");
  EXPECT_EQ(test::slurp(d + "/study.xml"), "the user's file\n");
}

TEST(OutputFolder, WithoutCommitTheEarlierResultStaysAndIsMarked) {
  const std::string d = test::tempDir("outfolder") + "/out";
  fs::create_directories(d);
  writeTextAtomically(d + "/summary.json", "{\"old\": 1}\n");
  {
    OutputFolder f(d, kOwned);
    writeTextAtomically(f.file("summary.json"), "{\"new\": 1}\n");
  }  // a failed run: no commit
  EXPECT_EQ(entries(d), (std::set<std::string>{"summary.json", "last_run_failed.txt"}));
  EXPECT_EQ(test::slurp(d + "/summary.json"), "{\"old\": 1}\n");
  // The next successful run removes the mark.
  {
    OutputFolder f(d, kOwned);
    writeTextAtomically(f.file("summary.json"), "{\"new\": 2}\n");
    f.commit();
  }
  EXPECT_EQ(entries(d), std::set<std::string>{"summary.json"});
}

TEST(OutputFolder, AFailedFirstRunLeavesNoFolder) {
  const std::string parent = test::tempDir("outfolder");
  { OutputFolder f(parent + "/a/b", kOwned); }
  EXPECT_FALSE(fs::exists(parent + "/a/b"));
}

TEST(OutputFolder, RemovesWhatAKilledRunLeft) {
  const std::string d = test::tempDir("outfolder") + "/out";
  const std::string dead = std::to_string(deadPid());
  fs::create_directories(d + "/.gaitapp-run." + dead + "/normal");
  fs::create_directories(d + "/.gaitapp-old." + dead);
  fs::create_directories(d + "/.report.tmp1a2b3c");  // an older version's report stage
  writeTextAtomically(d + "/.summary.json.tmp" + dead + ".77", "partial");
  writeTextAtomically(d + "/.notes.tmp" + dead, "not an owned entry's: kept");
  OutputFolder f(d, kOwned);
  const std::string staging = fs::path(f.path()).filename().string();
  EXPECT_EQ(entries(d), (std::set<std::string>{".gaitapp.lock", staging, ".notes.tmp" + dead}));
}

TEST(OutputFolder, ASecondRunIntoTheSameFolderIsRefusedWithThePid) {
  const std::string d = test::tempDir("outfolder") + "/out";
  OutputFolder first(d, kOwned);
  // Another process: flock locks belong to the open file, so test from a child.
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      OutputFolder second(d, kOwned);
      _exit(10);  // got the lock: wrong
    } catch (const InputError& e) {
      const std::string m = e.what();
      _exit(m.find("output folder in use by PID " + std::to_string(getppid())) != std::string::npos ? 0 : 11);
    }
    _exit(12);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(OutputFolder, TheLockIsReleasedAndItsFileRemoved) {
  const std::string d = test::tempDir("outfolder") + "/out";
  { OutputFolder f(d, kOwned); f.commit(); }
  EXPECT_FALSE(fs::exists(d + "/.gaitapp.lock"));
  OutputFolder again(d, kOwned);  // no "in use"
  EXPECT_TRUE(fs::exists(d + "/.gaitapp.lock"));
}

TEST(OutputFolder, RefusesTheFileSystemRoot) {
  try {
    OutputFolder f("/", kOwned);
    FAIL() << "wrote into /";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("file-system root"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OutputFolder("/tmp/../", kOwned), InputError);
}

TEST(OutputFolder, PlainNames) {
  const SourceLoc loc{"s.xml", 2, "GaitStudy"};
  EXPECT_NO_THROW(requirePlainName("gmed_weakness", loc, "study name"));
  for (const char* bad : {"../../x", "a/b", ".", "..", "", "a\\b"})
    EXPECT_THROW(requirePlainName(bad, loc, "study name"), InputError) << bad;
}

TEST(StaleTemporaries, OnlyThoseOfDeadProcessesAreRemoved) {
  const std::string d = test::tempDir("stale");
  const std::string dead = std::to_string(deadPid()), live = std::to_string(getpid());
  for (const std::string& n : {".v.mp4.tmp" + dead, ".v.mp4.tmp" + live, ".v.mp4.tmp" + dead + ".ab", ".w.mp4.tmp" + dead,
                                std::string("v.mp4")})
    std::ofstream(d + "/" + n) << "x";  // not writeTextAtomically: it would clean them itself
  EXPECT_EQ(removeStaleTemporaries(d + "/v.mp4"), 2);
  EXPECT_EQ(entries(d), (std::set<std::string>{".v.mp4.tmp" + live, ".w.mp4.tmp" + dead, "v.mp4"}));
}

}  // namespace
}  // namespace gaitapp
