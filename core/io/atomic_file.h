#pragma once
// Atomic file output: content goes to a temporary file in the target's folder, is made
// durable, then renamed over the target. A writer that throws half-way leaves the target
// untouched and removes the temporary. A run's files share one durable commit point
// (AtomicFileSet, OutputFolder::commit) instead of one fsync wait per file (docs/io.md).
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace gaitapp {

/// Calls `write` with a stream to a temporary beside `path`, then makes it durable and renames
/// it to `path`. If `write` throws, or any step fails, the temporary is removed, `path` is left
/// as it was, and the exception propagates (I/O failures become InputError naming `path`).
/// Inside an OutputFolder's staging folder the file is renamed at once and made durable by the
/// folder's commit (with all the run's files), not here.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Several files with one durable commit point: write() puts each file's content in its
/// temporary beside the target; commit() makes all temporaries durable together
/// (syncTogether) and renames each into place. Destroyed without commit() (an error
/// before the end of the run): the temporaries are removed and no target changes.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  ~AtomicFileSet();
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  /// Writes the content of `path` to its temporary (errors as writeFileAtomically).
  void write(const std::string& path, const std::function<void(std::ostream&)>& writer);
  /// Durable, then renamed into place, in the order written. Throws InputError naming the file.
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // (temporary, target)
};

/// Makes the files durable together: the writeback of every file is started first
/// (sync_file_range), then each is fsynced, so that one journal commit carries them all rather
/// than one commit per file. names[i] is the path errors name for files[i]. Throws InputError.
void syncTogether(const std::vector<std::string>& files, const std::vector<std::string>& names);

/// Convenience: atomically writes a whole string.
void writeTextAtomically(const std::string& path, const std::string& text);

/// An output folder checked up front: it is created if missing and proven writable by
/// creating and removing a probe file, so a run fails before work starts, not after.
class OutputDir {
 public:
  /// Throws InputError("<dir>: output folder is not writable: <reason>") if unusable.
  explicit OutputDir(const std::string& dir);
  const std::string& path() const { return dir_; }
  /// dir/name
  std::string file(const std::string& name) const;

 private:
  std::string dir_;
};

}  // namespace gaitapp
