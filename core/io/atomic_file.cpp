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

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = temporaryBeside(path);
  removeStaleTemporaries(path);  // what a killed writer of the same file left
  try {
    // Write the content to the temporary.
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) {
        throw InputError(SourceLoc{path, 0, ""},
                         std::string("cannot create output file: ") + std::strerror(errno));
      }
      write(out);
      out.flush();
      if (!out) throw InputError(SourceLoc{path, 0, ""}, "write failed (disk full?)");
    }
    // Swap it in: atomic, not fsync'ed (docs/io.md "Atomic output").
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
      throw InputError(SourceLoc{path, 0, ""},
                       std::string("cannot rename temporary into place: ") + std::strerror(errno));
    }
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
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
