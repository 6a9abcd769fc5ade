#pragma once
// Helpers shared by the `gaitapp sweep` tests (sweep_command_test.cpp,
// sweep_continuation_command_test.cpp).
#include <sys/wait.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "test_support.h"

namespace gaitapp::test {

/// sweep.tsv without its last column (wall_s): what must not depend on threads or ranks.
inline std::string sweepRowsWithoutTimes(const std::string& tsvPath) {
  std::istringstream in(slurp(tsvPath));
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind('\t')) + "\n";
  return out;
}

/// True when mpirun is on the PATH (Debian: openmpi-bin).
inline bool mpirunAvailable() { return std::system("command -v mpirun >/dev/null 2>&1") == 0; }

/// Runs `mpirun -np 3 --oversubscribe gaitapp sweep DIR/sweep.xml --out DIR/out` (rank 0 hands
/// out the studies, two worker ranks run them) with both streams in DIR/log; returns the exit
/// status and the log (in `out`).
inline RunResult mpirunSweep(const std::string& dir) {
  // ASAN_OPTIONS: in the sanitizer suite (scripts/sanitize.sh) LeakSanitizer must see whole
  // allocation stacks in the ranks. Open MPI dlopens its MCA components and libpmix and unloads
  // them in MPI_Finalize, and Debian builds them without frame pointers, so ASan's default fast
  // unwinder stops at their first frame, an "<unknown module>" by exit time, and no suppression
  // can match. fast_unwind_on_malloc=0 unwinds with DWARF info when the memory is allocated,
  // while the modules are loaded: the stacks then reach the Open MPI libraries that
  // tests/fuzz/lsan.supp names (docs/errors.md, "Sanitizer suite"). Other builds ignore it.
  const std::string cmd =
      "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:fast_unwind_on_malloc=0\" "
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "mpirun -np 3 --oversubscribe '" + gaitappExe() + "' sweep '" + dir + "/sweep.xml' --out '" + dir +
      "/out' >'" + dir + "/log' 2>&1";
  const int rc = std::system(cmd.c_str());
  RunResult r;
  r.exitCode = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(dir + "/log");
  return r;
}

}  // namespace gaitapp::test
