#include "core/gait/walk_summary.h"

namespace gaitapp {

namespace {
LegValues legs(const std::array<double, 2>& v) { return {v[0], v[1]}; }
}  // namespace

WalkMetricsSummary summarizeWalkMetrics(const WalkRecord& r, const WalkMetrics& m) {
  WalkMetricsSummary s;
  s.cycleStart = m.events.cycleStart;
  s.cycleTime = m.cycleTime;
  s.cadence = m.cadence;
  s.speed = m.speed;
  s.strideLength = m.strideLength;
  s.stepLength = m.stepLength;
  s.stanceFraction = legs(m.stanceFraction);
  s.kneeFlexionAtHeelStrike = legs(m.kneeFlexionAtHeelStrike);
  s.kneeFlexionStanceMin = legs(m.kneeFlexionStanceMin);
  s.kneeFlexionSwingPeak = legs(m.kneeFlexionSwingPeak);
  s.pelvisListRange = m.pelvisListRange;
  s.pelvisTiltRange = m.pelvisTiltRange;
  s.pelvisRotationRange = m.pelvisRotationRange;
  s.frontalAngularMomentumP2p = m.frontalAngularMomentumP2P;
  s.verticalAngularMomentumP2p = m.verticalAngularMomentumP2P;
  s.earlySwingHipFlexionMoment = legs(m.earlySwingHipFlexionMoment);
  s.soForceJump = {m.forceJump, m.forceJumpMuscle, m.forceJumpTime, m.forceJumpPercent, m.forceJumpPeak};
  s.closure.worst = m.closureWorst;
  s.closure.worstCoordinate = m.closureWorstCoordinate;
  for (size_t c = 0; c < m.closure.size(); ++c) s.closure.perCoordinate.emplace_back(r.coordinates[c], m.closure[c]);
  return s;
}

WalkComparisonSummary summarizeWalkComparison(const WalkComparison& c, const WalkRecord* reference) {
  WalkComparisonSummary s;
  if (c.hasReference && reference) {
    auto& curves = s.curves.emplace();
    for (const CurveComparison& k : c.curves)
      curves.emplace_back(k.coordinate, CurveSummary{k.rms, k.r, k.min, k.max, k.refMin, k.refMax});
    s.reference = summarizeWalkMetrics(*reference, c.reference);
    s.pelvisListRatio = c.pelvisListRatio;
    s.pelvisTiltRatio = c.pelvisTiltRatio;
    s.pelvisRotationRatio = c.pelvisRotationRatio;
    s.frontalAngularMomentumRatio = c.frontalAngularMomentumRatio;
  }
  if (c.emgAgreementMean >= 0) {
    auto& e = s.emgTimingAgreement.emplace();
    e.mean = c.emgAgreementMean;
    for (const auto& [g, v] : c.emgAgreement) e.groups.emplace_back(g, v);
  }
  return s;
}

KeyedList<CriterionSummary> summarizeCriteria(const std::vector<Criterion>& rows) {
  KeyedList<CriterionSummary> out;
  for (const Criterion& k : rows) {
    if (!k.measured) continue;
    CriterionSummary s{k.id, k.what, k.unit, k.value, std::nullopt, std::nullopt};
    if (!k.goal().empty()) s.goal = k.goal(), s.met = k.met();
    out.emplace_back(k.key, s);
  }
  return out;
}

}  // namespace gaitapp
