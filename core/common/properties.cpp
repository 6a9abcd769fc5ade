#include "core/common/properties.h"

#include <algorithm>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace gaitapp {

namespace {
std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}
}  // namespace

double parseDouble(const std::string& text, const SourceLoc& loc) {
  std::string t = trim(text);
  if (t.empty()) throw InputError(loc, "expected a number, got an empty value");
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0')
    throw InputError(loc, "expected a number, got '" + t + "'");
  if (!std::isfinite(v)) throw InputError(loc, "expected a finite number, got '" + t + "'");
  return v;
}

std::vector<double> parseDoubles(const std::string& text, const SourceLoc& loc) {
  std::vector<double> out;
  std::istringstream is(text);
  std::string tok;
  while (is >> tok) out.push_back(parseDouble(tok, loc));
  return out;
}

bool parseBool(const std::string& text, const SourceLoc& loc) {
  std::string t = trim(text);
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  throw InputError(loc, "expected true or false, got '" + t + "'");
}

void rejectUnknownKeys(const PropertyMap& props, const std::vector<std::string>& known, const std::string& owner) {
  for (const auto& kv : props.values) {
    if (std::find(known.begin(), known.end(), kv.first) != known.end()) continue;
    // An empty group element (<ik/>) of known settings (ik.kp) says nothing: allowed.
    const std::string group = kv.first + ".";
    if (kv.second.text.empty() &&
        std::any_of(known.begin(), known.end(), [&](const std::string& k) { return k.rfind(group, 0) == 0; }))
      continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(props.locOf(kv.first), "unknown element <" + kv.first + "> in " + owner + "; known: " + list);
  }
}

SourceLoc PropertyMap::locOf(const std::string& key) const {
  SourceLoc l = loc;
  auto it = values.find(key);
  if (it != values.end()) {
    l.line = it->second.line;
    l.element = key;
  }
  return l;
}

double PropertyMap::getDouble(const std::string& key, double defaultValue) const {
  auto it = values.find(key);
  if (it == values.end()) return defaultValue;
  return parseDouble(it->second.text, locOf(key));
}

double PropertyMap::requireDouble(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end()) throw InputError(loc, "missing required property <" + key + ">");
  return parseDouble(it->second.text, locOf(key));
}

std::string PropertyMap::getString(const std::string& key, const std::string& defaultValue) const {
  auto it = values.find(key);
  return it == values.end() ? defaultValue : trim(it->second.text);
}

bool PropertyMap::getBool(const std::string& key, bool defaultValue) const {
  auto it = values.find(key);
  return it == values.end() ? defaultValue : parseBool(it->second.text, locOf(key));
}

std::vector<double> PropertyMap::getDoubles(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end()) return {};
  return parseDoubles(it->second.text, locOf(key));
}

}  // namespace gaitapp
