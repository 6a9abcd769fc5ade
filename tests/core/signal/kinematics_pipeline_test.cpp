// The OpenSim 4.6 InverseDynamicsTool kinematics pipeline on subject01_walk1:
// pad(n/2) + lowpassIIR(6 Hz) + deg->rad + GCVSplineSet(5) derivatives, against the
// tool's own q, u, udot (reference data; skipped when ../shared is absent).
#include <cmath>
#include <cstdio>
#include <iostream>

#include <gtest/gtest.h>

#include "core/io/table.h"
#include "core/signal/gcv_spline.h"
#include "core/signal/lowpass.h"
#include "max_error.h"
#include "test_support.h"

namespace gaitapp {
namespace {

struct Pipeline {
  Table filtered;  // padded, filtered, in rad
};

Pipeline runPipeline(const std::string& ikPath) {
  Table ik = readStorage(ikPath);
  EXPECT_TRUE(ik.inDegrees());
  Table padded = padTable(ik, ik.nrow() / 2);
  Table filtered = lowpassIIRTable(padded, 6.0);
  // Every coordinate except the pelvis translations is rotational.
  std::vector<std::string> rotational;
  for (const auto& l : filtered.labels)
    if (l != "pelvis_tx" && l != "pelvis_ty" && l != "pelvis_tz") rotational.push_back(l);
  degreesToRadians(filtered, rotational);
  return {filtered};
}

// Largest |a - b| over matching labels, relative to the largest |ref|, with where it occurs.
test::MaxError maxRelativeDiff(const Table& a, const Table& ref) {
  double scale = 0;
  for (int c = 0; c < ref.ncol(); ++c)
    for (int r = 0; r < ref.nrow(); ++r) scale = std::max(scale, std::abs(ref.data(r, c)));
  test::MaxError e;
  for (int c = 0; c < ref.ncol(); ++c) {
    int ca = a.columnIndex(ref.labels[c]);
    for (int r = 0; r < ref.nrow(); ++r)
      e.add((a.data(r, ca) - ref.data(r, c)) / scale,
            [&] { return ref.labels[c] + " at t " + std::to_string(ref.time[r]); });
  }
  return e;
}

TEST(KinematicsPipeline, ReproducesInverseDynamicsToolKinematics) {
  GAITAPP_REQUIRE_REFERENCE(ikPath, "subject01_walk1/subject01_walk1_ik.mot");
  GAITAPP_REQUIRE_REFERENCE(qPath, "subject01_walk1/subject01_walk1_ID_kinematics_q.sto");
  GAITAPP_REQUIRE_REFERENCE(uPath, "subject01_walk1/subject01_walk1_ID_kinematics_u.sto");
  GAITAPP_REQUIRE_REFERENCE(aPath, "subject01_walk1/subject01_walk1_ID_kinematics_udot.sto");
  Pipeline p = runPipeline(ikPath);
  Table qRef = readStorage(qPath), uRef = readStorage(uPath), aRef = readStorage(aPath);

  // The filtered time stamps are the tool's frame times.
  test::MaxError worstTime;
  for (int r = 0; r < qRef.nrow(); ++r) {
    double best = 1e9;
    for (int k = 0; k < p.filtered.nrow(); ++k) best = std::min(best, std::abs(p.filtered.time[k] - qRef.time[r]));
    worstTime.add(best, [&] { return "row " + std::to_string(r); });
  }
  EXPECT_TRUE(worstTime.within(1e-12));

  GcvSplineSet splines(p.filtered);
  const char* names[3] = {"q", "u", "udot"};
  const Table* refs[3] = {&qRef, &uRef, &aRef};
  const double tol[3] = {1e-10, 1e-10, 1e-9};  // relative to the largest |ref| (measured 7e-14, 8e-13, 9e-12)
  for (int order = 0; order < 3; ++order) {
    Table mine = splines.evalTable(refs[order]->time, order);
    test::MaxError err = maxRelativeDiff(mine, *refs[order]);
    std::cout << "[pipeline] " << names[order] << " max |err| / max |ref| = " << err << "\n";
    EXPECT_TRUE(err.within(tol[order])) << names[order];
  }
}

}  // namespace
}  // namespace gaitapp
