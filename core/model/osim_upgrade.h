#pragma once
// Up-conversion of OpenSim 3.x model documents (Version < 40000) to the 4.0 layout the .osim
// reader reads, as OpenSim 4's updateFromXMLNode does it (docs/model_representation.md,
// "OpenSim 3.0 files"): joints move from inside their child body to a JointSet with
// PhysicalOffsetFrames, the ground body becomes <Ground>, inertia_xx.. become <inertia>,
// <body>/<coordinate> references become sockets, isDisabled becomes appliesForce/isEnforced.
#include <string>

#include <tinyxml2.h>

namespace gaitapp {

/// Rewrites `model` (the <Model> element of a document of version 30000..39999) in place.
/// Throws InputError (file, line, element) for what it cannot convert (a reversed joint).
void upgradeOsim30(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* model, const std::string& file);

}  // namespace gaitapp
