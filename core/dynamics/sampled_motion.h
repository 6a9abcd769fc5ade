#pragma once
// The speeds and accelerations of a sampled motion as every reader of its file reconstructs
// them (docs/gait_pipeline.md, "The motion as written"): OpenSim's InverseDynamicsTool and
// StaticOptimization without a low-pass filter, and `gaitapp id` / `gaitapp so`, fit the
// interpolating natural quintic spline (GCVSpline, degree 5, error variance 0) through each
// coordinate's samples and differentiate it at the sample times.
#include "core/dynamics/motion.h"

namespace gaitapp {

/// Replaces m.u and m.udot by the first and second derivatives, at m.time, of the
/// interpolating natural quintic spline through each column of m.q. Needs >= 6 frames
/// (InputError otherwise).
void differentiateAsWritten(Motion& m);

}  // namespace gaitapp
