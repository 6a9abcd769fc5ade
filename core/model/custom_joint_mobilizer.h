#pragma once
// The mobilizer of an OpenSim CustomJoint, as a Simbody Custom mobilizer that allocates
// nothing per call. Same kinematics as Simbody's MobilizedBody::FunctionBased (which
// OpenSim uses): X_FM rotation = R(a1, f1) R(a2, f2) R(a3, f3) (body-fixed, about the
// normalized rotation axes), translation = f4 a4 + f5 a5 + f6 a6 in F, q = u (N = identity),
// with each spatial function of at most one of the joint's coordinates.
// See docs/model_representation.md, section "CustomJoint mobilizer".
#include <array>
#include <memory>

#include <Simbody.h>

#include "core/model/function.h"

namespace gaitapp {

/// One TransformAxis of a CustomJoint as the mobilizer evaluates it.
struct CustomJointAxis {
  SimTK::Vec3 direction{1, 0, 0};              // axis in F (normalized by the mobilizer)
  std::shared_ptr<const Function1D> function;  // of the coordinate; null for a constant axis
  int mobility = -1;                           // joint coordinate (0..nu-1) it depends on, -1: constant
  double constant = 0;                         // value of a constant axis, rad or m
};

/// Adds a body mobilized by a CustomJoint with nu (1..6) coordinates to parent; axes are
/// rotation1..3 then translation1..3. The two groups of axes must each be linearly
/// independent (the builder makes them so). Returns the new body's index.
/// exactHDot: the exact time derivative of H in every layout; otherwise Simbody's
/// FunctionBased formula (OpenSim's), the same where rotation k is driven by mobility k alone.
SimTK::MobilizedBodyIndex addCustomJointMobilizer(SimTK::MobilizedBody& parent, const SimTK::Transform& X_PF,
                                                  const SimTK::Body& body, const SimTK::Transform& X_BM, int nu,
                                                  const std::array<CustomJointAxis, 6>& axes, bool exactHDot);

}  // namespace gaitapp
