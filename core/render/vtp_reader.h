#pragma once
// Reader for VTK XML PolyData (.vtp) surface meshes, the bone geometry OpenSim models name in
// <attached_geometry> (Geometry folders). Every DataArray encoding VTK writes for them:
// format="ascii"; format="binary" (inline base64), uncompressed or with
// compressor="vtkZLibDataCompressor" (blocks); format="appended" with
// <AppendedData encoding="base64">; header_type UInt32 or UInt64, either byte_order, any
// integer or float type. Raw appended data (encoding="raw", not XML text) is refused.
// The layout of the binary forms: docs/rendering.md "VTK PolyData files".
#include <string>

#include "core/render/scene.h"

namespace gaitapp {

/// Reads points, optional point normals and polygons (fan-triangulated) of `path`.
/// Throws InputError naming the file, line and element on anything unsupported or malformed
/// (bad base64, a compressed block that does not inflate to its size, an index out of range).
TriangleMesh readVtp(const std::string& path);

}  // namespace gaitapp
