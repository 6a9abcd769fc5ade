#pragma once
// A walk set beside a measured one (issue 17, criteria 3 and 4; docs/gait_metrics.md): both
// cycles cut right heel strike to right heel strike from their ground forces and normalized
// to 0-100 %; hip flexion, knee and ankle RMS difference and Pearson r; pelvis ranges and the
// frontal angular momentum against the measured walk's; and the on/off timing of the static-
// optimization activations against an EMG timing table (Perry's, read at run time).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/gait/gait_metrics.h"

namespace gaitapp {

/// Signals over one cycle at n evenly spaced points from 0 to 100 % (both ends included).
/// Rotational coordinates in degrees. Throws InputError naming a coordinate the record lacks.
Eigen::MatrixXd normalizedCycle(const WalkRecord& r, const GaitEvents& e, const std::vector<std::string>& coordinates,
                                int n = 101);

/// RMS of a - b.
double rmsDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
/// Pearson correlation of a and b (0 when either is constant).
double pearsonR(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// A muscle group's EMG bursts, % of the cycle from initial contact.
struct EmgGroup {
  std::string name;
  std::vector<std::string> muscles;             // their mean activation stands for the group
  std::vector<std::pair<double, double>> on;    // bursts [from, to], %
  int line = 0;                                 // in the table
};

/// Reads an EMG timing table: '#' comments, a header `group muscles on_off`, then one row
/// per group, tab-separated: name, muscle names (space-separated), bursts `a-b;c-d` in %.
/// Throws InputError naming the file and line of a malformed row.
std::vector<EmgGroup> readEmgTiming(const std::string& path);

/// Fraction of the cycle (100 points at the centres of 1 % bins) where the group is on in
/// the record's activations (mean over its muscles above `onFraction` of its cycle peak)
/// exactly when the table says it is. Throws InputError naming a muscle the record lacks.
double emgTimingAgreement(const WalkRecord& r, const GaitEvents& e, const EmgGroup& g, double onFraction = 0.25);

/// One curve against the measured one.
struct CurveComparison {
  std::string coordinate;
  double rms = 0, r = 0;         // deg, -
  double min = 0, max = 0;       // this walk's range, deg
  double refMin = 0, refMax = 0; // the measured walk's, deg
};

struct WalkComparison {
  std::vector<CurveComparison> curves;  // hip_flexion_r, knee_angle_r, ankle_angle_r
  // Ranges and their ratio to the measured walk's (this / measured).
  bool hasReference = false;                // false: only the EMG timing was compared
  double pelvisListRatio = -1, pelvisTiltRatio = -1, pelvisRotationRatio = -1;  // -1: no reference
  double frontalAngularMomentumRatio = -1;  // -1: either walk lacks it
  WalkMetrics reference;                    // the measured walk's own measures
  // EMG timing (empty without a table).
  std::vector<std::pair<std::string, double>> emgAgreement;  // group, fraction of the cycle
  double emgAgreementMean = -1;                              // -1: no table
};

/// Compares a walk (its record and measures) with a measured one (when `reference` is not
/// null), and with the EMG table when `emg` is not empty.
WalkComparison compareWalks(const WalkRecord& walk, const WalkMetrics& metrics, const WalkRecord* reference,
                            const std::vector<EmgGroup>& emg);

}  // namespace gaitapp
