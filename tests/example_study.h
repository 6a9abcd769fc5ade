#pragma once
// A bundled example study loaded for a test: the study, the bundled model, its planner and
// the initial parameters p (shared by tests that run the pipeline or the planner directly).
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/model/model.h"
#include "core/plan/planner.h"
#include "core/study/study_spec.h"

namespace gaitapp::test {

struct ExampleStudy {
  StudySpec study;
  std::unique_ptr<Model> model;
  std::unique_ptr<Planner> planner;
  Eigen::VectorXd p0;  // the study's initial p
};

/// examples/<name>/study.xml with the builtin registry; lives until the process ends.
const ExampleStudy& exampleStudy(const std::string& name);

}  // namespace gaitapp::test
