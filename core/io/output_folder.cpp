#include "core/io/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>

#include "core/common/error.h"
#include "core/io/atomic_file.h"

namespace fs = std::filesystem;

namespace gaitapp {

namespace {

const char* const kLockName = ".gaitapp.lock";
const char* const kStagingPrefix = ".gaitapp-run.";
const char* const kOldPrefix = ".gaitapp-old.";
const char* const kIncomplete = "INCOMPLETE.txt";
const char* const kFailed = "last_run_failed.txt";

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// The PID at the start of s (digits), or -1.
long leadingPid(const std::string& s) {
  size_t n = 0;
  while (n < s.size() && n < 10 && s[n] >= '0' && s[n] <= '9') ++n;
  return n == 0 ? -1 : std::atol(s.substr(0, n).c_str());
}

std::string utcNow() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::tm tm {};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

// The PID written in a lock file ("?" when unreadable).
std::string lockOwner(int fd) {
  char buf[32] = {0};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "?" : s;
}

}  // namespace

void requirePlainName(const std::string& name, const SourceLoc& loc, const std::string& what) {
  if (name.empty() || name == "." || name == ".." || name.find_first_of("/\\") != std::string::npos)
    throw InputError(loc, what + " '" + name + "' must be a plain name (no '/', not '.' or '..'): it names the output folder");
}

std::string committedPath(const std::string& path) {
  const std::string marker = std::string("/") + kStagingPrefix;
  const size_t at = path.find(marker);
  if (at == std::string::npos) return path;
  size_t end = at + marker.size();
  while (end < path.size() && path[end] >= '0' && path[end] <= '9') ++end;
  return path.substr(0, at) + path.substr(end);
}

bool processAlive(long pid) { return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

int removeStaleTemporaries(const std::string& target) {
  const fs::path t(target);
  const fs::path parent = t.parent_path().empty() ? fs::path(".") : t.parent_path();
  const std::string prefix = "." + t.filename().string() + ".tmp";
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!startsWith(name, prefix)) continue;
    const long pid = leadingPid(name.substr(prefix.size()));
    if (pid < 0 || pid == getpid() || processAlive(pid)) continue;
    std::error_code rec;
    if (fs::remove_all(it->path(), rec) > 0) ++removed;
  }
  return removed;
}

FolderLock::FolderLock(const std::string& dir) : dir_(dir), file_((fs::path(dir) / kLockName).string()) {
  const SourceLoc loc{dir, 0, ""};
  std::error_code ec;
  if (dir.empty()) throw InputError(loc, "output folder is empty");
  const fs::path abs = fs::absolute(dir, ec).lexically_normal();
  if (!ec && abs == abs.root_path())
    throw InputError(loc, "refusing to write results into the file-system root (give a folder below it)");
  if (!fs::exists(dir, ec)) {
    created_ = fs::create_directories(dir, ec);
    if (ec) throw InputError(loc, "output folder is not writable: cannot create it: " + ec.message());
  }
  if (!fs::is_directory(dir, ec)) throw InputError(loc, "output folder is not writable: not a folder");
  // Lock the file; if it was removed or replaced between open and flock (its owner ending),
  // the lock is on a stale inode: try again with the file now at the path.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      const std::string why = std::strerror(errno);
      if (created_) fs::remove(dir, ec);
      throw InputError(loc, "output folder is not writable: " + why);
    }
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const std::string owner = lockOwner(fd_);
      ::close(fd_);
      fd_ = -1;
      throw InputError(loc, "output folder in use by PID " + owner + " (another gaitapp run); wait for it or choose another --out");
    }
    struct stat a {}, b {};
    if (fstat(fd_, &a) == 0 && stat(file_.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) break;
    ::close(fd_);
    fd_ = -1;
  }
  if (fd_ < 0) throw InputError(loc, "cannot lock the output folder");
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock holds without the PID; only the message of a second run is poorer.
  }
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());
  ::close(fd_);
}

OutputFolder::OutputFolder(const std::string& dir, std::vector<std::string> ownedNames)
    : dir_(dir), owned_(std::move(ownedNames)), lock_(dir) {
  // What killed runs left: staging and swap folders, temporaries of owned entries. The lock
  // is ours, so no live run owns them.
  std::error_code ec;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    bool stale = startsWith(name, kStagingPrefix) || startsWith(name, kOldPrefix);
    for (const auto& o : owned_) stale = stale || startsWith(name, "." + o + ".tmp");
    std::error_code rec;
    if (stale) fs::remove_all(it->path(), rec);
  }
  staging_ = (fs::path(dir_) / (kStagingPrefix + std::to_string(getpid()))).string();
  fs::create_directory(staging_, ec);
  if (ec) throw InputError(SourceLoc{dir_, 0, ""}, "output folder is not writable: " + ec.message());
}

std::string OutputFolder::file(const std::string& name) const { return (fs::path(staging_) / name).string(); }

void OutputFolder::commit() {
  const SourceLoc loc{dir_, 0, ""};
  const fs::path d(dir_), old = d / (kOldPrefix + std::to_string(getpid()));
  std::error_code ec;
  // The run's one durable point: every staged file (written without its own fsync,
  // writeFileAtomically) is made durable together before any of them replaces an earlier one.
  std::vector<std::string> staged, names;
  for (fs::recursive_directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) staged.push_back(it->path().string()), names.push_back(committedPath(staged.back()));
  if (ec) throw InputError(loc, "cannot commit the results: " + ec.message());
  syncTogether(staged, names);
  writeTextAtomically((d / kIncomplete).string(),
                      "A gaitapp run (PID " + std::to_string(getpid()) + ", " + utcNow() +
                          ") was replacing the results in this folder when it stopped: they may mix two runs.\n"
                          "Run the command again.\n");
  fs::create_directory(old, ec);
  if (ec) throw InputError(loc, "cannot commit the results: " + ec.message());
  // The earlier owned entries aside (summary.json first: without it a result is not complete),
  // then the new ones in (summary.json last).
  std::vector<std::string> order = owned_;
  auto summary = std::find(order.begin(), order.end(), "summary.json");
  if (summary != order.end()) std::rotate(order.begin(), summary, summary + 1);
  for (const auto& name : order)
    if (fs::symlink_status(d / name, ec).type() != fs::file_type::not_found) {
      fs::rename(d / name, old / name, ec);
      if (ec) throw InputError(loc, "cannot move the earlier '" + name + "' aside: " + ec.message());
    }
  fs::remove(d / kFailed, ec);
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (fs::exists(fs::path(staging_) / *it, ec)) {
      fs::rename(fs::path(staging_) / *it, d / *it, ec);
      if (ec) throw InputError(loc, "cannot move '" + *it + "' into place: " + ec.message());
    }
  fs::remove(d / kIncomplete, ec);
  committed_ = true;
  fs::remove_all(old, ec);
  fs::remove_all(staging_, ec);
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (committed_) return;
  // Earlier outputs stay, marked as not this run's.
  bool earlier = false;
  for (const auto& name : owned_) earlier = earlier || fs::exists(fs::path(dir_) / name, ec);
  if (earlier) {
    try {
      writeTextAtomically((fs::path(dir_) / kFailed).string(),
                          "The last gaitapp run into this folder (PID " + std::to_string(getpid()) + ", " + utcNow() +
                              ") stopped before it finished (its error is on its stderr);\n"
                              "the results here are from an earlier run.\n");
    } catch (const std::exception&) {
    }
  } else if (lock_.createdFolder()) {
    // Only the lock file is left in a folder this run made: remove both.
    size_t n = 0;
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().filename() != kLockName) ++n;
    if (n == 0) {
      fs::remove(fs::path(dir_) / kLockName, ec);
      fs::remove(dir_, ec);
    }
  }
}

}  // namespace gaitapp
