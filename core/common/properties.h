#pragma once
// A plain, XML-free bag of named scalar properties with the line each came from.
// Readers flatten an element's leaf children into dotted keys
// ("ForceVelocityCurve.isometric_slope"); plugins read them with typed getters
// that throw InputError naming the file, line and element.
#include <map>
#include <string>
#include <vector>

#include "core/common/error.h"

namespace gaitapp {

struct PropertyValue {
  std::string text;  // raw text content, trimmed
  int line = 0;      // line in the source file
};

class PropertyMap {
 public:
  SourceLoc loc;                                // the owning element
  std::map<std::string, PropertyValue> values;  // dotted key -> value

  bool has(const std::string& key) const { return values.count(key) > 0; }
  /// Finite double; default if absent. Throws InputError on a non-number or NaN/inf.
  double getDouble(const std::string& key, double defaultValue) const;
  /// Finite double that must be present.
  double requireDouble(const std::string& key) const;
  std::string getString(const std::string& key, const std::string& defaultValue) const;
  bool getBool(const std::string& key, bool defaultValue) const;
  std::vector<double> getDoubles(const std::string& key) const;
  /// Location of a key (the owning element's if absent).
  SourceLoc locOf(const std::string& key) const;
};

/// Throws InputError at the first key of `props` that is not in `known`, naming the key, the
/// owner (e.g. "<planner type=\"eipm\">") and the known keys. Studies use it so that a
/// misspelt setting is an error instead of a silently ignored default.
void rejectUnknownKeys(const PropertyMap& props, const std::vector<std::string>& known, const std::string& owner);

/// Parses a finite double from text; throws InputError(loc, ...) if it is not one.
double parseDouble(const std::string& text, const SourceLoc& loc);
/// Parses whitespace-separated finite doubles.
std::vector<double> parseDoubles(const std::string& text, const SourceLoc& loc);
/// Parses "true"/"false"/"1"/"0".
bool parseBool(const std::string& text, const SourceLoc& loc);

}  // namespace gaitapp
