#pragma once
// Readers of OpenSim's wrapping elements: a frame's WrapObjectSet (WrapCylinder, WrapSphere,
// WrapEllipsoid, WrapTorus) and a GeometryPath's PathWrapSet. Used by the .osim reader;
// errors are InputErrors naming the element. See docs/wrapping.md.
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "core/model/model_spec.h"

namespace gaitapp {

/// The members of `set` (a <WrapObjectSet>) fixed to body `body`, appended to `out`.
void readWrapObjectSet(const std::string& file, const tinyxml2::XMLElement* set, const std::string& body,
                       std::vector<WrapObjectSpec>& out);

/// The members of `set` (a <PathWrapSet>) of muscle `muscle`.
std::vector<PathWrapSpec> readPathWrapSet(const std::string& file, const tinyxml2::XMLElement* set,
                                          const std::string& muscle);

}  // namespace gaitapp
