#pragma once
// Whether planEipm accepts p (it refuses with an InputError naming the parameter).
#include "core/common/error.h"
#include "core/plan/eipm.h"

namespace gaitapp::test {

inline bool plansEipm(const EipmParams& p) {
  try {
    planEipm(p);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace gaitapp::test
