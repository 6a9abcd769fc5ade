#pragma once
// What a study's <weakness> does to the model (docs/optimization.md, "Weakness"; this is the
// one statement of it, and core/so/static_optimization.cpp is where it acts):
//  * deactivate (paper eq. 9): the muscles keep full strength in static optimization; their
//    force integral is what the outer optimization minimizes (muscle_force_integral).
//  * weaken: the muscles' maximum isometric force F0 is scaled by the strength k in (0, 1],
//    so both the active force (a F0 f_L f_V) and the passive fiber force shrink by k, and so
//    do the F_min..F_max bounds of static optimization; the activation bound stays a <= 1.
//    Torque they cannot supply goes to the reserves, which muscle_capacity_penalty /
//    reserve_penalty penalize.
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/objective/objective.h"
#include "core/study/study_spec.h"

namespace gaitapp {

struct Weakness {
  bool present = false;            // the study has a <weakness>
  WeaknessMode mode = WeaknessMode::kDeactivate;
  double strength = 1;             // k (weaken), -
  std::vector<int> muscles;        // weakened muscles, ascending model indices
  std::vector<std::string> names;  // their names
  std::vector<double> forceScale;  // nmuscle: factor on F0 (k for weakened muscles in mode
                                   // weaken, else 1), -
  /// One line, e.g. "weaken glut_med1_r glut_med2_r to 50 % (F0 x 0.5, shortfall to reserves)".
  std::string describe() const;
  /// The force scale static optimization applies: forceScale in mode weaken, else empty (1).
  std::vector<double> soForceScale() const;
};

/// "deactivate" or "weaken" (the study file's words).
const char* weaknessModeName(WeaknessMode mode);

/// Resolves the spec's names / glob patterns (fnmatch) against the model's muscle names
/// (model order). A pattern matching nothing throws InputError at the <weakness> element
/// (file:line) naming the pattern.
Weakness resolveWeakness(const WeaknessSpec& spec, const std::vector<std::string>& muscleNames);

/// No weakness: empty muscle list, every force scale 1.
Weakness noWeakness(int nmuscle);

/// The coordinates (names, model coordinate order) the given muscles cross: those with a
/// nonzero moment arm |r| > 1e-9 m (or -) at the model's default pose or at +-0.3 rad
/// (m) on each coordinate in turn (so a moment arm that vanishes at one pose is not missed).
std::vector<std::string> weaknessCoordinates(const Model& model, const std::vector<int>& muscles);

/// The ObjectiveContext for a study: muscle names, weakened muscles and their coordinates.
ObjectiveContext objectiveContext(const Model& model, const Weakness& weakness);

}  // namespace gaitapp
