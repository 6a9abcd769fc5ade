#pragma once
// The clinical signature of a weakened muscle group (docs/study.md, "Signatures"): which
// group a weakness is (hip abductors, gluteus maximus, vasti, plantarflexors, hip flexors)
// and the quantities a clinician reads for it (trunk tilt and hip abduction moment for the
// hip abductors, trunk extension and hip extension moment for the gluteus maximus, ...), as
// series over the cycle and as the numbers of issue 18's criteria (peaks over the cycle and
// over the right leg's loading response). The report draws them; summary.json lists them.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/gait/gait_result.h"

namespace gaitapp {

/// One signature quantity: a series over the cycle (per frame) and its summary number.
struct SignatureQuantity {
  std::string key;    // summary.json key, e.g. "peak_hip_abduction_moment_nm"
  std::string title;  // panel title, e.g. "Hip abduction moment (right)"
  std::string unit;   // of the series and the number, e.g. "N m"
  std::function<Eigen::VectorXd(const GaitResult&)> series;  // nframe; empty: a number only
  std::function<double(const GaitResult&)> value;            // the criterion's number
};

struct WeaknessSignature {
  std::string group;                      // "hip abductors", ... or "" when no group matches
  std::string label;                      // short, e.g. "GMED+GMIN"
  std::vector<std::string> rightMuscles;  // the weakened muscles of the right (support) leg
  std::vector<SignatureQuantity> quantities;
};

/// The signature of a set of weakened muscles (model names): the group with the most
/// muscles in the set (none: group "", the muscles' label, no quantities).
WeaknessSignature weaknessSignature(const std::vector<std::string>& weakMuscles);

/// Frames of the right leg's loading response: from right initial contact while both feet
/// are on the ground (empty when the cycle has none).
std::vector<int> loadingResponseFrames(const GaitResult& r);

}  // namespace gaitapp
