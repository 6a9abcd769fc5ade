#include "core/sweep/sweep_book.h"

#include <fnmatch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/io/atomic_file.h"
#include "core/io/json_fields.h"

namespace gaitapp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Sum of the force integrals of the muscles matching the patterns, "-" without patterns.
std::string weakIntegral(const GaitSummary& gait, const std::vector<std::string>& patterns) {
  if (patterns.empty()) return "-";
  double s = 0;
  for (const auto& [name, v] : gait.muscleForceIntegral)
    for (const auto& p : patterns)
      if (fnmatch(p.c_str(), name.c_str(), 0) == 0) {
        s += v;
        break;
      }
  return num(s);
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? "-" : s;
}

// The gait numbers of a row; their columns are named by summary.json's keys.
double GaitSummary::* const kGaitFields[] = {&GaitSummary::speed, &GaitSummary::thoraxFrontalRange,
                                             &GaitSummary::thoraxLeanTowardStance,
                                             &GaitSummary::frontalAngularMomentumP2p,
                                             &GaitSummary::peakHipAbductionMomentPerKg, &GaitSummary::maxReserveTorque};

// A complete summary.json: reads as a StudySummary (a damaged file, valid JSON with other
// types or without a field included, counts as missing and is rerun), and the optimization
// (if any) was not interrupted.
std::optional<StudySummary> completeSummary(const std::string& text, const std::string& file) {
  if (text.empty()) return std::nullopt;
  try {
    StudySummary s = parseStudySummary(text, file);
    if (s.optimization && s.optimization->interrupted()) return std::nullopt;
    return s;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// A study folder a run left mid-swap (core/io/output_folder.h) holds no complete result.
bool midSwap(const std::string& dir) {
  std::error_code ec;
  return fs::exists(fs::path(dir) / "INCOMPLETE.txt", ec);
}

}  // namespace

std::vector<std::string> sweepColumns(const SweepSpec& spec) {
  std::vector<std::string> c = {"id"};
  for (const auto& a : spec.axes) c.push_back(a.name);
  c.push_back("status");
  for (auto f : kGaitFields) c.push_back(std::string("normal_") + jsonKeyOf(f));
  c.push_back("normal_weak_force_integral_ns");
  for (auto f : kGaitFields) c.push_back(std::string("gait_") + jsonKeyOf(f));
  for (const char* f : {"gait_weak_force_integral_ns", "objective_final", "iterations", "feasibility", "error", "wall_s"})
    c.push_back(f);
  return c;
}

std::string sweepRow(const SweepSpec& spec, const SweepStudy& study, const StudyOutcome& o) {
  std::vector<std::string> cells = {study.id};
  for (const auto& l : study.labels) cells.push_back(l);
  cells.push_back(o.status.empty() ? "pending" : o.status);
  const StudySummary* sum = o.status == "ok" && o.summary ? &*o.summary : nullptr;
  const OptimizationSummary* opt = sum && sum->optimization ? &*sum->optimization : nullptr;
  // The study's resulting gait: the pathological one when it optimized, else the normal one.
  for (const GaitSummary* g : {sum ? &sum->normal : nullptr, sum ? &sum->gait() : nullptr}) {
    for (auto f : kGaitFields) cells.push_back(g ? num(g->*f) : "-");
    cells.push_back(g ? weakIntegral(*g, study.weakenedPatterns) : "-");
  }
  cells.push_back(opt ? num(opt->objectiveFinal) : "-");
  cells.push_back(opt ? num(opt->iterations) : "-");
  // summary.json's status of the resulting gait (docs/study.md, "Feasibility").
  cells.push_back(sum && sum->status ? *sum->status : "-");
  cells.push_back(o.status == "ok" ? "-" : oneLine(o.error));
  cells.push_back(o.status.empty() ? "-" : num(o.wallSeconds));
  std::string row;
  for (size_t i = 0; i < cells.size(); ++i) row += (i ? "\t" : "") + cells[i];
  return row;
}

StudyOutcome readStudyOutcome(const std::string& dir, int exitCode, double wallSeconds) {
  StudyOutcome o;
  o.exitCode = exitCode;
  o.wallSeconds = wallSeconds;
  std::optional<StudySummary> summary =
      exitCode == 0 ? completeSummary(slurp(dir + "/summary.json"), dir + "/summary.json") : std::nullopt;
  if (summary && !midSwap(dir)) {
    o.status = "ok";
    o.wallSeconds = summary->wallSeconds;
    o.summary = std::move(summary);
    return o;
  }
  o.status = exitCode == 130 || exitCode == 128 + 2 || exitCode == 128 + 15 ? "interrupted" : "failed";
  // The error: the study's own one-line message (the last "gaitapp:" line of its log).
  std::istringstream log(slurp(dir + "/log.txt"));
  std::string line, last;
  for (std::string l; std::getline(log, l);) {
    if (!l.empty()) last = l;
    if (l.rfind("gaitapp:", 0) == 0 && l.find("warning:") == std::string::npos) line = l;
  }
  if (line.empty()) line = last;
  o.error = "exit " + std::to_string(exitCode) + (exitCode > 128 ? " (signal " + std::to_string(exitCode - 128) + ")" : "") +
            (line.empty() ? "" : ": " + line);
  if (exitCode == 0) o.error += " (no complete summary.json)";
  return o;
}

SweepBook::SweepBook(const SweepSpec& spec, const std::vector<SweepStudy>& studies, const std::string& outDir,
                     bool retryFailed, std::ostream* progress)
    : spec_(spec),
      studies_(studies),
      seeds_(studies.size()),
      seeded_(studies.size(), false),
      started_(studies.size(), false),
      outDir_(outDir),
      progress_(progress),
      outcomes_(studies.size()) {
  start_ = nowSeconds();
  OutputDir root(outDir);
  for (const auto& s : studies_) {
    GAITAPP_DEMAND(s.predecessor < s.index, "a continuation study comes after its predecessor");
    const std::string dir = studyDir(s.index);
    // A continuation study whose predecessor has no outcome yet cannot be judged: pending.
    const bool waits = s.predecessor >= 0 && outcomes_[s.predecessor].status.empty();
    if (!waits) seed(s.index);
    const bool same = !waits && slurp(dir + "/study.xml") == s.studyXml;
    if (same && completeSummary(slurp(dir + "/summary.json"), dir + "/summary.json") && !midSwap(dir)) {
      outcomes_[s.index] = readStudyOutcome(dir, 0, 0);
      outcomes_[s.index].reused = true;
      ++reused_;
      ++done_;
      continue;
    }
    const std::string failed = same ? slurp(dir + "/failed.txt") : "";
    if (!failed.empty() && !retryFailed) {
      json f = json::parse(failed, nullptr, false);
      StudyOutcome o;
      o.status = "failed";
      o.reused = true;
      if (!f.is_discarded()) {
        o.exitCode = f.value("exit", 1);
        o.error = f.value("error", "");
        o.wallSeconds = f.value("wall_s", 0.0);
      }
      outcomes_[s.index] = o;
      ++reused_;
      ++done_;
      ++failed_;
      continue;
    }
    // Pending: nothing of an earlier, different or unfinished run may be mistaken for results.
    std::error_code ec;
    for (const char* f : {"summary.json", "failed.txt"}) fs::remove(dir + "/" + f, ec);
    pending_.push_back(s.index);
  }
  writeTable();
  if (progress_)
    *progress_ << "sweep " << spec.name << ": " << total() << " studies, " << (reused_ - failed_) << " complete, "
               << failed_ << " failed kept" << (retryFailed ? "" : " (--retry-failed reruns them)") << ", "
               << pending_.size() << " to run" << std::endl;
}

void SweepBook::seed(int index) {
  SweepStudy& s = studies_[index];
  if (seeded_[index] || s.predecessor < 0) return;
  const int j = s.predecessor;
  GAITAPP_DEMAND(!outcomes_[j].status.empty(), "a continuation study is seeded after its predecessor ran");
  seed(j);
  NamedParameters p = outcomes_[j].status == "ok" ? finalParameters(outcomes_[j].summary) : NamedParameters();
  seeds_[index] = p.empty() ? seeds_[j] : p;
  s.studyXml = seededStudyXml(s.studyXml, seeds_[index]);
  seeded_[index] = true;
}

int SweepBook::nextReady() {
  for (int i : pending_) {
    if (started_[i]) continue;
    const int j = studies_[i].predecessor;
    if (j >= 0 && (outcomes_[j].status.empty() || outcomes_[j].status == "interrupted")) continue;
    seed(i);
    started_[i] = true;
    return i;
  }
  return -1;
}

int SweepBook::notStarted() const {
  int n = 0;
  for (int i : pending_) n += started_[i] ? 0 : 1;
  return n;
}

int SweepBook::maxConcurrent() const {
  std::vector<bool> pendingNow(studies_.size(), false);
  for (int i : pending_) pendingNow[i] = true;
  int n = 0;
  for (int i : pending_) {
    const int j = studies_[i].predecessor;
    if (j < 0 || !pendingNow[j]) ++n;
  }
  return n;
}

std::string SweepBook::studyDir(int index) const { return (fs::path(outDir_) / studies_[index].id).string(); }

void SweepBook::record(int index, const StudyOutcome& outcome) {
  outcomes_[index] = outcome;
  ++done_;
  ++ranDone_;
  if (outcome.status == "failed") ++failed_;
  if (outcome.status == "interrupted") ++interrupted_;
  if (outcome.status == "failed") {
    json f;
    f["exit"] = outcome.exitCode;
    f["error"] = outcome.error;
    f["wall_s"] = outcome.wallSeconds;
    writeTextAtomically(studyDir(index) + "/failed.txt", f.dump() + "\n");
  }
  writeTable();
  if (!progress_) return;
  // done / total, failures, ETA from this run's throughput.
  const double elapsed = nowSeconds() - start_;
  const int left = total() - done_;
  char eta[64] = "";
  if (left > 0) std::snprintf(eta, sizeof eta, "  ETA %.0f s", elapsed / ranDone_ * left);
  char line[512];
  std::snprintf(line, sizeof line, "ran: %s %s %.1f s  [%d/%d done, %d failed%s]%s", studies_[index].id.c_str(),
                outcome.status.c_str(), outcome.wallSeconds, done_, total(), failed_,
                reused_ ? (", " + std::to_string(reused_) + " reused").c_str() : "", eta);
  *progress_ << line;
  if (outcome.status != "ok") *progress_ << "\n    " << outcome.error;
  *progress_ << std::endl;
}

void SweepBook::writeTable() const {
  std::string text;
  const auto cols = sweepColumns(spec_);
  for (size_t i = 0; i < cols.size(); ++i) text += (i ? "\t" : "") + cols[i];
  text += "\n";
  for (const auto& s : studies_) text += sweepRow(spec_, s, outcomes_[s.index]) + "\n";
  writeTextAtomically((fs::path(outDir_) / "sweep.tsv").string(), text);
}

}  // namespace gaitapp
