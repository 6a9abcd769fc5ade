#pragma once
// A result folder that always holds one complete run's result (docs/errors.md, "Output
// folders"). A run locks the folder, removes what killed runs left in it, writes its outputs
// into a staging folder inside it and moves them into place only when everything is written:
//
//   <dir>/.gaitapp.lock          flock'ed for the run; holds the PID; removed at the end
//   <dir>/.gaitapp-run.<pid>/    this run's outputs while it runs (staging)
//   <dir>/.gaitapp-old.<pid>/    the earlier outputs while they are swapped out (commit)
//   <dir>/INCOMPLETE.txt         only while the swap runs (a few renames): if it remains, a
//                                run died mid-swap and the folder mixes two runs
//   <dir>/last_run_failed.txt    the last run stopped (error, signal) before it finished: the
//                                outputs beside it are an earlier complete run's
//
// Only the entries the command owns (ownedNames: normal/, summary.json, ...) are replaced;
// other files in the folder (a sweep's study.xml and log.txt, the user's own) are kept, which
// is why the staging folder lives inside the folder rather than beside it (the parent may
// not be writable, and the folder is not the run's alone).
#include <string>
#include <vector>

#include "core/common/error.h"

namespace gaitapp {

/// An exclusive lock on a folder: flock on <dir>/.gaitapp.lock, which holds the owner's PID.
/// Creates dir if needed. Throws InputError("<dir>: output folder in use by PID N") when
/// another process holds it, and "output folder is not writable: ..." when it cannot be made.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir);
  /// Removes the lock file and releases the lock.
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  /// True when this lock created dir.
  bool createdFolder() const { return created_; }

 private:
  std::string dir_, file_;
  int fd_ = -1;
  bool created_ = false;
};

class OutputFolder {
 public:
  /// Locks dir, removes a dead run's staging and swap folders and the temporaries of owned
  /// entries (".<name>.tmp..."), and creates this run's staging folder.
  OutputFolder(const std::string& dir, std::vector<std::string> ownedNames);
  /// Without commit(): removes the staging folder; when dir holds earlier owned outputs,
  /// writes last_run_failed.txt beside them; removes dir if this run created it and it is empty.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The staging folder: write every output here.
  const std::string& path() const { return staging_; }
  /// staging/name
  std::string file(const std::string& name) const;
  /// The folder the outputs end in.
  const std::string& finalPath() const { return dir_; }

  /// Replaces dir's owned entries by the staged ones (earlier ones not staged are removed
  /// too) and removes last_run_failed.txt. Throws InputError on a file-system failure.
  void commit();

 private:
  std::string dir_, staging_;
  std::vector<std::string> owned_;
  FolderLock lock_;
  bool committed_ = false;
};

/// Removes the temporaries ".<name>.tmp<pid>..." beside `target` (the pattern of
/// writeFileAtomically and Mp4Writer) whose process <pid> no longer runs; returns how many.
int removeStaleTemporaries(const std::string& target);

/// Throws InputError(loc, ...) unless name can name a folder inside another: not empty, not
/// "." or "..", no '/' or '\\' (a study name such as "../../x" must not escape out/).
void requirePlainName(const std::string& name, const SourceLoc& loc, const std::string& what);

/// A path inside a staging folder as it will be after the commit (".../out/.gaitapp-run.123/
/// normal/x.sto" -> ".../out/normal/x.sto"), for messages; other paths unchanged.
std::string committedPath(const std::string& path);

/// True when a process with this PID exists (kill(pid, 0)).
bool processAlive(long pid);

}  // namespace gaitapp
