#include "core/io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace gaitapp {
namespace {

int entryCount(const std::string& dir) {
  int n = 0;
  for (auto& e : fs::directory_iterator(dir)) n += 1, (void)e;
  return n;
}

TEST(AtomicFile, WritesContent) {
  std::string d = test::tempDir("atomic");
  writeTextAtomically(d + "/a.txt", "hello\n");
  EXPECT_EQ(test::slurp(d + "/a.txt"), "hello\n");
}

TEST(AtomicFile, ThrowingWriterLeavesOldFileAndNoTemporary) {
  std::string d = test::tempDir("atomic");
  writeTextAtomically(d + "/a.txt", "old\n");
  EXPECT_THROW(writeFileAtomically(d + "/a.txt",
                                   [](std::ostream& os) {
                                     os << "partial new content";
                                     throw InputError("writer failed half-way");
                                   }),
               InputError);
  EXPECT_EQ(test::slurp(d + "/a.txt"), "old\n");
  EXPECT_EQ(entryCount(d), 1);
}

TEST(AtomicFile, ThrowingWriterCreatesNoFile) {
  std::string d = test::tempDir("atomic");
  EXPECT_THROW(writeFileAtomically(d + "/b.txt", [](std::ostream&) { throw InputError("no"); }), InputError);
  EXPECT_TRUE(fs::is_empty(d));
}

// A set of files: none is in place before commit(); after it, all are, with no temporary left.
TEST(AtomicFile, FileSetPlacesEveryFileAtCommitOnly) {
  std::string d = test::tempDir("atomic");
  writeTextAtomically(d + "/a.txt", "old a\n");
  {
    AtomicFileSet files;
    files.write(d + "/a.txt", [](std::ostream& os) { os << "new a\n"; });
    files.write(d + "/b.txt", [](std::ostream& os) { os << "new b\n"; });
    EXPECT_EQ(test::slurp(d + "/a.txt"), "old a\n");
    EXPECT_FALSE(fs::exists(d + "/b.txt"));
    files.commit();
  }
  EXPECT_EQ(test::slurp(d + "/a.txt"), "new a\n");
  EXPECT_EQ(test::slurp(d + "/b.txt"), "new b\n");
  EXPECT_EQ(entryCount(d), 2);
}

// An error after some files of the set were written: no target changes, no temporary stays.
TEST(AtomicFile, FileSetWithoutCommitChangesNothing) {
  std::string d = test::tempDir("atomic");
  writeTextAtomically(d + "/a.txt", "old a\n");
  EXPECT_THROW(
      {
        AtomicFileSet files;
        files.write(d + "/a.txt", [](std::ostream& os) { os << "new a\n"; });
        files.write(d + "/b.txt", [](std::ostream& os) {
          os << "half of b";
          throw InputError("writer failed half-way");
        });
        files.commit();
      },
      InputError);
  EXPECT_EQ(test::slurp(d + "/a.txt"), "old a\n");
  EXPECT_EQ(entryCount(d), 1);
}

TEST(AtomicFile, OutputDirCreatesMissingFolder) {
  std::string d = test::tempDir("atomic") + "/new/sub";
  OutputDir out(d);
  EXPECT_TRUE(fs::is_directory(d));
  EXPECT_TRUE(fs::is_empty(d));
  EXPECT_EQ(out.file("x.sto"), d + "/x.sto");
}

TEST(AtomicFile, OutputDirRejectsAFile) {
  std::string d = test::tempDir("atomic");
  writeTextAtomically(d + "/plain", "x");
  try {
    OutputDir out(d + "/plain");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not writable"), std::string::npos) << e.what();
  }
}

// Unwritable for every user, root included (the read-only-folder case below skips as root).
TEST(AtomicFile, OutputDirRejectsFolderUnderAFile) {
  std::string d = test::tempDir("atomic");
  writeTextAtomically(d + "/plain", "x");
  EXPECT_THROW(OutputDir out(d + "/plain/sub"), InputError);
  EXPECT_EQ(test::slurp(d + "/plain"), "x");
}

TEST(AtomicFile, OutputDirRejectsFolderOnAFilesystemNoOneCanWrite) {
  // procfs refuses new entries to root as well.
  EXPECT_THROW(OutputDir out("/proc/gaitapp_test_output"), InputError);
  EXPECT_FALSE(fs::exists("/proc/gaitapp_test_output"));
}

TEST(AtomicFile, OutputDirRejectsReadOnlyFolder) {
  std::string d = test::tempDir("atomic") + "/ro";
  fs::create_directories(d);
  fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(d.c_str(), W_OK) == 0) GTEST_SKIP() << "running as a user that can write anywhere";
  EXPECT_THROW(OutputDir out(d), InputError);
  fs::permissions(d, fs::perms::owner_all);
}

}  // namespace
}  // namespace gaitapp
