#pragma once
// Atomic file output: content goes to a temporary file in the target's folder, then is
// renamed over the target. A writer that throws half-way (or a killed process) leaves the
// target untouched and removes the temporary (or leaves it for the next writer to remove).
#include <functional>
#include <ostream>
#include <string>

namespace gaitapp {

/// Calls `write` with a stream to a temporary beside `path`, then renames it to `path` (no
/// fsync: atomic, not durable across a power loss; docs/io.md). If `write` throws, or any step fails, the temporary is removed, `path` is left as
/// it was, and the exception propagates (I/O failures become InputError naming `path`).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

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
