#pragma once
// JSON output files (summary.json, ...): written atomically, and never with a non-finite
// number. nlohmann::json prints NaN and infinities as `null`, which would hide a numerical
// failure behind a file that parses; such a value is refused as a NumericalError naming the
// file and the key (docs/errors.md).
#include <string>

#include <nlohmann/json.hpp>

namespace gaitapp {

/// Throws NumericalError("writing <path>", 0, "<key path>", ...) at the first NaN or infinity
/// in j (key path like "normal.speed_m_s" or "optimization.p_final.x_oto").
void requireFiniteJson(const nlohmann::ordered_json& j, const std::string& path);

/// requireFiniteJson, then writes j.dump(indent) and a newline atomically to path.
void writeJsonAtomically(const std::string& path, const nlohmann::ordered_json& j, int indent = 2);

}  // namespace gaitapp
