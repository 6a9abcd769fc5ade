#pragma once
// The bookkeeping of one sweep run, shared by the local and the MPI runner: which studies
// already have complete results (resume), the outcome of each study, sweep.tsv (rewritten
// atomically after every study) and the progress line.
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/study/study_summary.h"
#include "core/sweep/sweep_expand.h"

namespace gaitapp {

/// What running one study gave.
struct StudyOutcome {
  std::string status;       // "ok", "failed", "interrupted" ("" = not run yet)
  int exitCode = 0;         // the study's exit status (or 128 + signal)
  std::string error;        // one line, for failed / interrupted
  std::optional<StudySummary> summary;  // the study's summary.json, read (status ok)
  double wallSeconds = 0;   // the study's wall time (summary.json wall_s when ok)
  bool reused = false;      // found complete (or failed) from an earlier run
};

/// Runs one study file into an output folder with a thread budget; returns its exit status.
/// Called in a child process (core/sweep/study_process.h).
using StudyFunction = std::function<int(const std::string& studyFile, const std::string& outDir, int threads)>;

/// The sweep.tsv columns: id, the axes, status, the headline numbers, error, wall_s.
std::vector<std::string> sweepColumns(const SweepSpec& spec);

/// One sweep.tsv row (no newline). Numbers with 6 significant digits; "-" where absent.
std::string sweepRow(const SweepSpec& spec, const SweepStudy& study, const StudyOutcome& outcome);

/// The outcome of a finished study from its folder: ok when summary.json is complete (not
/// interrupted), else the error from failed.txt or the last "gaitapp:" line of log.txt.
StudyOutcome readStudyOutcome(const std::string& dir, int exitCode, double wallSeconds);

class SweepBook {
 public:
  /// Looks at every study's folder under outDir: a study whose study.xml equals the expanded
  /// one and whose summary.json is complete is reused; one that failed before is reused as
  /// failed unless retryFailed; anything else (missing, stale, interrupted) is pending and its
  /// old files are removed. Writes sweep.tsv (pending rows included).
  SweepBook(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
            bool retryFailed, std::ostream* progress);

  const std::vector<int>& pending() const { return pending_; }
  /// The next pending study that can start now (not started yet; a continuation study only
  /// once its predecessor has an outcome, its file then seeded with the predecessor's optimum
  /// p, or with the predecessor's own seed when that one failed), marked started; -1: none yet.
  int nextReady();
  /// Pending studies not started yet.
  int notStarted() const;
  /// How many pending studies can run at once at most: the number of continuation chains
  /// (a study without predecessor is a chain of its own) with a pending study.
  int maxConcurrent() const;
  /// A study as it runs (a continuation study's file seeded once nextReady returned it).
  const SweepStudy& study(int index) const { return studies_[index]; }
  int total() const { return static_cast<int>(studies_.size()); }
  int reused() const { return reused_; }
  int done() const { return done_; }
  int failed() const { return failed_; }
  int interrupted() const { return interrupted_; }
  std::string studyDir(int index) const;

  /// Records a study's outcome (writes failed.txt for a failure), rewrites sweep.tsv and
  /// prints the progress line (done / total, failures, ETA with `running` studies in flight).
  void record(int index, const StudyOutcome& outcome);

  /// sweep.tsv, atomically.
  void writeTable() const;

 private:
  // A continuation study's initial p from its predecessor's outcome, into its study file.
  void seed(int index);

  const SweepSpec& spec_;
  std::vector<SweepStudy> studies_;   // copies: continuation studies' files get seeded
  std::vector<NamedParameters> seeds_;  // per study: the initial p it was seeded with (empty: base)
  std::vector<bool> seeded_, started_;
  std::string outDir_;
  std::ostream* progress_;
  std::vector<StudyOutcome> outcomes_;
  std::vector<int> pending_;
  int reused_ = 0, done_ = 0, failed_ = 0, interrupted_ = 0, ranDone_ = 0;
  double start_ = 0;  // steady clock, s
};

}  // namespace gaitapp
