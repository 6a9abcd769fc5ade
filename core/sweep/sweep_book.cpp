#include "core/sweep/sweep_book.h"

#include <fnmatch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/atomic_file.h"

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

std::string num(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", j[key].get<double>());
  return b;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Sum of the force integrals of the muscles matching the patterns, "-" without patterns.
std::string weakIntegral(const json& gait, const std::vector<std::string>& patterns) {
  if (patterns.empty() || !gait.is_object() || !gait.contains("muscle_force_integral_ns")) return "-";
  double s = 0;
  for (const auto& [name, v] : gait["muscle_force_integral_ns"].items())
    for (const auto& p : patterns)
      if (fnmatch(p.c_str(), name.c_str(), 0) == 0) {
        s += v.get<double>();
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

const char* const kGaitFields[] = {"speed_m_s", "thorax_frontal_range_deg", "thorax_lean_toward_stance_deg",
                                   "frontal_angular_momentum_p2p", "peak_hip_abduction_moment_nm_per_kg",
                                   "max_reserve_torque_nm"};

// True when j[key] is absent or satisfies ok.
template <class F>
bool absentOr(const json& j, const char* key, F ok) {
  return !j.contains(key) || ok(j[key]);
}
bool isNumberObject(const json& j) {
  if (!j.is_object()) return false;
  for (const auto& [k, v] : j.items())
    if (!v.is_number()) return false;
  return true;
}
// A gait summary with the types the sweep reads: the headline numbers and the force integrals.
bool validGait(const json& g) {
  if (!g.is_object()) return false;
  for (const char* f : kGaitFields)
    if (!absentOr(g, f, [](const json& v) { return v.is_number(); })) return false;
  return absentOr(g, "muscle_force_integral_ns", isNumberObject);
}

// A complete summary.json: parses, has the types the sweep reads (a damaged file, valid JSON
// with other types, counts as missing and is rerun), and the optimization (if any) was not
// interrupted.
bool completeSummary(const std::string& text) {
  if (text.empty()) return false;
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("normal") || !validGait(j["normal"])) return false;
  if (!absentOr(j, "pathological", validGait) || !absentOr(j, "wall_s", [](const json& v) { return v.is_number(); }))
    return false;
  if (j.contains("optimization")) {
    const json& o = j["optimization"];
    if (!o.is_object() || !o.contains("status") || !o["status"].is_string()) return false;
    for (const char* f : {"objective_final", "iterations"})
      if (!absentOr(o, f, [](const json& v) { return v.is_number(); })) return false;
    if (!absentOr(o, "p_final", isNumberObject)) return false;
    if (o["status"].get<std::string>().find("interrupted") != std::string::npos) return false;
  }
  return true;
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
  for (const char* f : kGaitFields) c.push_back(std::string("normal_") + f);
  c.push_back("normal_weak_force_integral_ns");
  for (const char* f : kGaitFields) c.push_back(std::string("gait_") + f);
  for (const char* f : {"gait_weak_force_integral_ns", "objective_final", "iterations", "feasibility", "error", "wall_s"})
    c.push_back(f);
  return c;
}

std::string sweepRow(const SweepSpec& spec, const SweepStudy& study, const StudyOutcome& o) {
  std::vector<std::string> cells = {study.id};
  for (const auto& l : study.labels) cells.push_back(l);
  cells.push_back(o.status.empty() ? "pending" : o.status);
  json j = o.status == "ok" ? json::parse(o.summaryJson, nullptr, false) : json();
  if (j.is_discarded()) j = json();
  const json none;
  const json& normal = j.is_object() && j.contains("normal") ? j["normal"] : none;
  // The study's resulting gait: the pathological one when it optimized, else the normal one.
  const json& gait = j.is_object() && j.contains("pathological") ? j["pathological"] : normal;
  for (const char* f : kGaitFields) cells.push_back(num(normal, f));
  cells.push_back(weakIntegral(normal, study.weakenedPatterns));
  for (const char* f : kGaitFields) cells.push_back(num(gait, f));
  cells.push_back(weakIntegral(gait, study.weakenedPatterns));
  const json& opt = j.is_object() && j.contains("optimization") ? j["optimization"] : none;
  cells.push_back(num(opt, "objective_final"));
  cells.push_back(num(opt, "iterations"));
  // summary.json's status of the resulting gait (docs/study.md, "Feasibility").
  cells.push_back(j.is_object() && j.contains("status") && j["status"].is_string() ? j["status"].get<std::string>() : "-");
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
  const std::string summary = slurp(dir + "/summary.json");
  if (exitCode == 0 && completeSummary(summary) && !midSwap(dir)) {
    o.status = "ok";
    o.summaryJson = summary;
    json j = json::parse(summary);
    if (j.contains("wall_s")) o.wallSeconds = j["wall_s"].get<double>();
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
    const std::string summary = same ? slurp(dir + "/summary.json") : "";
    if (same && completeSummary(summary) && !midSwap(dir)) {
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
  NamedParameters p = outcomes_[j].status == "ok" ? finalParameters(outcomes_[j].summaryJson) : NamedParameters();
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
