#include "core/common/properties.h"

#include <algorithm>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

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
  // Tokens as `istream >> string` splits them (C-locale white space); each read by
  // std::from_chars when it takes the whole token as a finite number (the same double as
  // strtod), else by parseDouble (its strtod and its messages).
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; };
  std::vector<double> out;
  const char* p = text.data();
  const char* end = p + text.size();
  while (true) {
    while (p < end && space(*p)) ++p;
    if (p == end) break;
    const char* b = p;
    while (p < end && !space(*p)) ++p;
    double v = 0;
    const auto r = std::from_chars(b, p, v);
    out.push_back(r.ec == std::errc() && r.ptr == p && std::isfinite(v) ? v : parseDouble(std::string(b, p), loc));
  }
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
  // A plain finite number between white space: std::from_chars (the same double as strtod),
  // without building the error location; anything else goes to parseDouble (strtod and its
  // messages). A tenth of a model's load went to this location and string trimming.
  const std::string& t = it->second.text;
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  const char* b = t.data();
  const char* e = b + t.size();
  while (b < e && space(*b)) ++b;
  while (e > b && space(e[-1])) --e;
  double v = 0;
  if (b < e) {
    const auto r = std::from_chars(b, e, v);
    if (r.ec == std::errc() && r.ptr == e && std::isfinite(v)) return v;
  }
  return parseDouble(t, locOf(key));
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
