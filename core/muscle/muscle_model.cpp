#include "core/muscle/muscle_model.h"

#include "core/common/error.h"

namespace gaitapp {

// Callers ask hasFiberState() first (core/setup/analyze_tool.cpp refuses such muscles at the
// analysis's line), so reaching these is a bug.
double MuscleModel::equilibriumFiberLength(double, double, double) const {
  throw InternalError("MuscleModel::equilibriumFiberLength", typeName(), "this muscle model has no fiber state");
}

TendonEquilibrium MuscleModel::tendonEquilibrium(double, double, double, double) const {
  throw InternalError("MuscleModel::tendonEquilibrium", typeName(), "this muscle model has no compliant tendon");
}

FiberState MuscleModel::fiberState(double, double, double, double) const {
  throw InternalError("MuscleModel::fiberState", typeName(), "this muscle model has no fiber state");
}

}  // namespace gaitapp
