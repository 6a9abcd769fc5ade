#pragma once
// The MarkerSet part of the .osim reader (core/model/osim_reader): model markers for
// marker-based inverse kinematics.
#include <functional>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "core/model/model_spec.h"

namespace gaitapp {

/// Resolves a socket path ("/bodyset/torso", "/ground", an offset frame) to its body.
using FrameResolver = std::function<FrameRef(const std::string& path, const SourceLoc& where)>;

/// Reads <MarkerSet><objects><Marker name=...> (socket_parent_frame, location, fixed).
/// Throws InputError at the element for an unknown child type, a missing name or frame, a
/// duplicate name or a location that is not 3 finite numbers.
std::vector<MarkerSpec> readMarkerSet(const std::string& file, const tinyxml2::XMLElement* set,
                                      const FrameResolver& resolve);

}  // namespace gaitapp
