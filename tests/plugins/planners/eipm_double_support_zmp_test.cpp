// The eipm planner's `double_support_zmp` setting reaches the EIPM (docs/eipm.md 3.8): with
// `smooth` the planned ZMP leaves the trailing toe at the leading foot's contact with zero
// forward rate, with the default `linear` at full rate; any other value is an input error
// at its line.
#include <cmath>
#include <map>

#include "core/common/error.h"
#include "core/common/registry.h"
#include "core/plan/planner.h"
#include "test_support.h"

namespace gaitapp {
namespace {

PropertyMap props(std::map<std::string, std::string> kv) {
  PropertyMap p;
  p.loc = SourceLoc{"study.xml", 7, "planner"};
  int line = 8;
  for (auto& [k, v] : kv) p.values[k] = PropertyValue{v, line++};
  return p;
}

// Forward ZMP rate just after the left foot's first contact (the right stance's OIC), m/s.
double zmpRateAfterContact(const PropertyMap& p) {
  auto planner = test::builtinRegistry().planners.create("eipm", p.loc, p);
  Eigen::VectorXd p0(planner->parameters().size());
  for (size_t i = 0; i < planner->parameters().size(); ++i) p0[i] = planner->parameters()[i].value;
  auto plan = planner->plan(p0);
  const auto stances = plan->stancePhases(1, 0.0, plan->cycleTime());
  EXPECT_FALSE(stances.empty());
  const double tIc = stances.empty() ? 0.0 : stances.front().tIc, h = 1e-5;
  PlanSample a, b;
  plan->sample(tIc + h, a);
  plan->sample(tIc + 2 * h, b);
  EXPECT_TRUE(a.stance[0] && a.stance[1]);  // double support
  return (b.zmp.x() - a.zmp.x()) / h;
}

TEST(EipmDoubleSupportZmp, SmoothLeavesTheToeWithZeroRate) {
  const double linear = zmpRateAfterContact(props({}));
  const double smooth = zmpRateAfterContact(props({{"double_support_zmp", "smooth"}}));
  EXPECT_GT(linear, 1.0);
  EXPECT_LT(std::abs(smooth), 1e-2);
}

TEST(EipmDoubleSupportZmp, UnknownLawIsAnInputErrorAtItsLine) {
  const PropertyMap p = props({{"double_support_zmp", "cubic"}});
  try {
    test::builtinRegistry().planners.create("eipm", p.loc, p);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 8);
    EXPECT_NE(e.message().find("linear or smooth"), std::string::npos);
  }
}

}  // namespace
}  // namespace gaitapp
