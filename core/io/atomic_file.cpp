#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/common/error.h"
#include "core/io/output_folder.h"

namespace fs = std::filesystem;

namespace gaitapp {

namespace {

// A fresh temporary name in the same folder as `path`, so rename() stays on one file system.
std::string temporaryBeside(const std::string& path) {
  static thread_local std::mt19937_64 rng(std::random_device{}());
  fs::path p(path);
  std::ostringstream name;
  // .<name>.tmp<pid>.<random>: the PID tells a later run whether its writer still lives.
  name << "." << p.filename().string() << ".tmp" << getpid() << "." << std::hex << rng();
  return (p.parent_path() / name.str()).string();
}

// Writes the content to a fresh temporary beside `path`; returns the temporary's name. On error
// the temporary is removed and the exception propagates.
std::string writeTemporary(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = temporaryBeside(path);
  removeStaleTemporaries(path);  // what a killed writer of the same file left
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(SourceLoc{path, 0, ""}, std::string("cannot create output file: ") + std::strerror(errno));
    }
    write(out);
    out.flush();
    if (!out) throw InputError(SourceLoc{path, 0, ""}, "write failed (disk full?)");
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  return tmp;
}

void renameIntoPlace(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw InputError(SourceLoc{path, 0, ""},
                     std::string("cannot rename temporary into place: ") + std::strerror(errno));
  }
}

}  // namespace

void syncTogether(const std::vector<std::string>& files, const std::vector<std::string>& names) {
  std::vector<int> fds;
  auto closeAll = [&] {
    for (int fd : fds)
      if (fd >= 0) ::close(fd);
  };
  // First pass: start every file's writeback, so that their blocks are allocated in the same
  // journal transaction; second pass: wait for each (the first fsync commits that transaction).
  for (size_t i = 0; i < files.size(); ++i) {
    const int fd = ::open(files[i].c_str(), O_RDONLY);
    if (fd < 0) {
      const std::string why = std::strerror(errno);
      closeAll();
      throw InputError(SourceLoc{names[i], 0, ""}, "cannot sync output file: " + why);
    }
    fds.push_back(fd);
    ::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);  // a hint: an error shows in the fsync
  }
  for (size_t i = 0; i < fds.size(); ++i)
    if (::fsync(fds[i]) != 0) {
      const std::string why = std::strerror(errno);
      closeAll();
      throw InputError(SourceLoc{names[i], 0, ""}, "cannot sync output file: " + why);
    }
  closeAll();
}

void AtomicFileSet::write(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  const std::string tmp = writeTemporary(path, writer);
  staged_.emplace_back(tmp, path);
}

void AtomicFileSet::commit() {
  std::vector<std::string> tmps, targets;
  for (const auto& [tmp, target] : staged_) tmps.push_back(tmp), targets.push_back(target);
  syncTogether(tmps, targets);
  while (!staged_.empty()) {
    renameIntoPlace(staged_.front().first, staged_.front().second);
    staged_.erase(staged_.begin());
  }
}

AtomicFileSet::~AtomicFileSet() {
  std::error_code ec;
  for (const auto& st : staged_) fs::remove(st.first, ec);
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (committedPath(path) != path) {
    // In a staging folder: made durable by OutputFolder::commit, with the run's other files.
    const std::string tmp = writeTemporary(path, write);
    try {
      renameIntoPlace(tmp, path);
    } catch (...) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw;
    }
    return;
  }
  AtomicFileSet one;
  one.write(path, write);
  one.commit();
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& os) { os << text; });
}

OutputDir::OutputDir(const std::string& dir) : dir_(dir) {
  const SourceLoc loc{dir, 0, ""};
  std::error_code ec;
  // Create the folder if needed.
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw InputError(loc, "output folder is not writable: cannot create it: " + ec.message());
  }
  if (!fs::is_directory(dir, ec)) throw InputError(loc, "output folder is not writable: not a folder");
  // Prove writability with a probe file.
  const std::string probe = (fs::path(dir) / ".gaitapp_write_probe").string();
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw InputError(loc, std::string("output folder is not writable: ") + std::strerror(errno));
  ::close(fd);
  fs::remove(probe, ec);
}

std::string OutputDir::file(const std::string& name) const { return (fs::path(dir_) / name).string(); }

}  // namespace gaitapp
