#include "core/io/json_file.h"

#include <cmath>

#include "core/common/error.h"
#include "core/io/atomic_file.h"
#include "core/io/output_folder.h"
#include "core/io/table.h"

namespace gaitapp {

namespace {

// Depth-first search for a non-finite number; `key` is the dotted path to j.
void check(const nlohmann::ordered_json& j, const std::string& key, const std::string& path) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (!std::isfinite(v))
      throw NumericalError("writing " + committedPath(path), 0, key.empty() ? std::string("value") : key,
                           formatDouble(v) + "; the file is not written");
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) check(it.value(), key.empty() ? it.key() : key + "." + it.key(), path);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) check(j[i], key + "[" + std::to_string(i) + "]", path);
  }
}

}  // namespace

void requireFiniteJson(const nlohmann::ordered_json& j, const std::string& path) { check(j, "", path); }

void writeJsonAtomically(const std::string& path, const nlohmann::ordered_json& j, int indent) {
  requireFiniteJson(j, path);
  writeTextAtomically(path, j.dump(indent) + "\n");
}

}  // namespace gaitapp
