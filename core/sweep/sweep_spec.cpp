#include "core/sweep/sweep_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/common/properties.h"
#include "core/io/xml_util.h"

namespace gaitapp {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

// <weakness><group name="gmed">glut_med*_r glut_med*_l</group>...</weakness>
SweepAxis readMuscles(const std::string& file, const XMLElement* e) {
  SweepAxis a;
  a.kind = SweepAxis::Kind::Muscles;
  a.name = "muscles";
  xml::requireKnown(file, e, {"group"});
  for (const XMLElement* g = e->FirstChildElement("group"); g; g = g->NextSiblingElement("group")) {
    const SourceLoc loc = xml::locOf(file, g);
    std::string label = xml::nameAttr(g), text = xml::text(g);
    if (label.empty()) throw InputError(loc, "a muscle group needs a name attribute (its label in ids and sweep.tsv)");
    if (words(text).empty()) throw InputError(loc, "muscle group '" + label + "' names no muscle");
    a.values.push_back({label, text});
  }
  return a;
}

// <strength>1 0.8 0.5</strength> or <strength from="1" to="0" step="0.2"/>, optionally
// continuation="true" (the values then sorted by decreasing k: the order the chain runs in).
SweepAxis readStrength(const std::string& file, const XMLElement* e) {
  SweepAxis a;
  a.kind = SweepAxis::Kind::Strength;
  a.name = "k";
  const SourceLoc loc = xml::locOf(file, e);
  if (const char* c = e->Attribute("continuation")) {
    const std::string v = c;
    if (v != "true" && v != "false") throw InputError(loc, "continuation must be true or false, got '" + v + "'");
    a.continuation = v == "true";
  }
  std::vector<double> ks;
  if (e->Attribute("from") || e->Attribute("to") || e->Attribute("step")) {
    if (!e->Attribute("from") || !e->Attribute("to") || !e->Attribute("step"))
      throw InputError(loc, "a strength range needs from, to and step attributes");
    const double from = parseDouble(e->Attribute("from"), loc), to = parseDouble(e->Attribute("to"), loc);
    const double step = std::abs(parseDouble(e->Attribute("step"), loc));
    if (!(step > 0)) throw InputError(loc, "strength range step must be > 0");
    const double dir = to >= from ? 1 : -1;
    // Counted as a double: a huge count (to = 1e300) would overflow the int conversion.
    const double count = std::floor(std::abs(to - from) / step + 1e-9);
    if (!(count <= 10000)) throw InputError(loc, "strength range has more than 10000 values");
    const int n = static_cast<int>(count);
    for (int i = 0; i <= n; ++i) ks.push_back(from + dir * i * step);
    if (std::abs(ks.back() - to) > 1e-9 * std::max(1.0, std::abs(to)))
      throw InputError(loc, "strength range from " + sweepNumber(from) + " by " + sweepNumber(step) +
                                " does not reach to=" + sweepNumber(to));
    ks.back() = to;
  } else {
    ks = parseDoubles(xml::text(e), loc);
  }
  if (ks.empty()) throw InputError(loc, "strength axis has no value");
  if (a.continuation) std::stable_sort(ks.begin(), ks.end(), [](double x, double y) { return x > y; });
  for (double k : ks) {
    if (!(k >= 0 && k <= 1)) throw InputError(loc, "strength k must be in [0, 1], got " + sweepNumber(k));
    a.values.push_back({sweepNumber(k), sweepNumber(k)});
  }
  return a;
}

// <models><model name="bundled"/><model name="s2">s2.osim</model></models>
SweepAxis readModels(const std::string& file, const XMLElement* e) {
  SweepAxis a;
  a.kind = SweepAxis::Kind::Model;
  a.name = "model";
  xml::requireKnown(file, e, {"model"});
  for (const XMLElement* m = e->FirstChildElement("model"); m; m = m->NextSiblingElement("model")) {
    const SourceLoc loc = xml::locOf(file, m);
    std::string path = xml::resolvePath(file, xml::text(m));
    std::string label = xml::nameAttr(m);
    if (label.empty()) label = path.empty() ? "bundled" : fs::path(path).stem().string();
    std::error_code ec;
    if (!path.empty() && !fs::exists(path, ec)) throw InputError(loc, "model file '" + path + "' does not exist");
    a.values.push_back({label, path});
  }
  return a;
}

// Element names separated by '/': each an XML name (a letter or '_', then letters, digits,
// '_', '-', '.'), so that "./model", "planner/../model" or "planner/@type" cannot address
// anything but an element of the study.
bool validSettingPath(const std::string& path) {
  std::istringstream is(path);
  std::string part;
  int parts = 0;
  while (std::getline(is, part, '/')) {
    ++parts;
    if (part.empty() || !(std::isalpha(static_cast<unsigned char>(part[0])) || part[0] == '_')) return false;
    for (char c : part)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  }
  return parts > 0 && path.back() != '/';
}

// <setting path="planner/step_length">0.5 0.55</setting> or <value> children (texts with spaces).
SweepAxis readSetting(const std::string& file, const XMLElement* e) {
  SweepAxis a;
  a.kind = SweepAxis::Kind::Setting;
  const SourceLoc loc = xml::locOf(file, e);
  a.path = e->Attribute("path") ? e->Attribute("path") : "";
  if (a.path.empty()) throw InputError(loc, "a setting axis needs a path attribute (e.g. path=\"planner/step_length\")");
  if (!validSettingPath(a.path))
    throw InputError(loc, "setting path '" + a.path + "' must be element names separated by '/' (each a letter or '_' "
                          "then letters, digits, '_', '-', '.'; no '.', '..', '@' or empty parts)");
  a.name = a.path;
  for (char& c : a.name)
    if (c == '/') c = '.';
  for (const char* top : {"model", "output", "plugins"})
    if (a.path == top || a.path.rfind(std::string(top) + "/", 0) == 0)
      throw InputError(loc, std::string("setting path '") + a.path + "': use the <models> axis or the sweep's own <output>");
  if (e->FirstChildElement()) {
    xml::requireKnown(file, e, {"value"});
    for (const XMLElement* v = e->FirstChildElement("value"); v; v = v->NextSiblingElement("value")) {
      std::string t = xml::text(v), label = t;
      for (char& c : label)
        if (c == ' ' || c == '\t' || c == '\n') c = '_';
      a.values.push_back({label, t});
    }
  } else {
    for (const auto& w : words(xml::text(e))) a.values.push_back({w, w});
  }
  if (a.values.empty()) throw InputError(loc, "setting axis '" + a.path + "' has no value");
  return a;
}

}  // namespace

std::string sweepNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v == 0 ? 0.0 : v);  // no "-0"
  return b;
}

SweepSpec readSweep(const std::string& path) { return parseSweep(xml::readFile(path), path); }

SweepSpec parseSweep(const std::string& xmlText, const std::string& path) {
  tinyxml2::XMLDocument doc;
  xml::parseText(doc, xmlText, path);
  const XMLElement* root = doc.RootElement();
  if (std::string(root->Name()) != "GaitSweep")
    throw InputError(xml::locOf(path, root), "not a gaitapp sweep (root element must be GaitSweep)");
  xml::requireKnown(path, root, {"study", "output", "threads", "axes", "description"});
  SweepSpec s;
  s.file = path;
  s.loc = xml::locOf(path, root);
  s.name = xml::nameAttr(root);
  if (s.name.empty()) s.name = fs::path(path).stem().string();
  const XMLElement* study = xml::requireChild(path, root, "study");
  s.baseStudyFile = xml::resolvePath(path, xml::text(study));
  std::error_code ec;
  if (s.baseStudyFile.empty() || !fs::is_regular_file(s.baseStudyFile, ec))
    throw InputError(xml::locOf(path, study), "base study '" + s.baseStudyFile + "' does not exist");
  s.outputDir = xml::resolvePath(path, xml::childText(root, "output", "out/" + s.name));
  const double threads = xml::childDouble(path, root, "threads", 0);
  // Checked as a double: a value beyond int would wrap in the conversion.
  if (!(threads >= 0 && threads <= 1024 && threads == std::floor(threads)))
    throw InputError(xml::locOf(path, xml::child(root, "threads")),
                     "threads must be a whole number in [0, 1024], got " + xml::childText(root, "threads"));
  s.threads = static_cast<int>(threads);
  const XMLElement* axes = xml::requireChild(path, root, "axes");
  xml::requireKnown(path, axes, {"weakness", "strength", "models", "setting"});
  std::set<std::string> seen;
  for (const XMLElement* e = axes->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    SweepAxis a = tag == "weakness" ? readMuscles(path, e)
                  : tag == "strength" ? readStrength(path, e)
                  : tag == "models"   ? readModels(path, e)
                                      : readSetting(path, e);
    a.loc = xml::locOf(path, e);
    if (a.values.empty()) throw InputError(a.loc, "axis '" + a.name + "' has no value");
    if (!seen.insert(a.name).second) throw InputError(a.loc, "axis '" + a.name + "' is given twice");
    std::set<std::string> labels;
    for (const auto& v : a.values)
      if (!labels.insert(v.label).second) throw InputError(a.loc, "axis '" + a.name + "' repeats the value '" + v.label + "'");
    s.axes.push_back(std::move(a));
  }
  if (s.axes.empty()) throw InputError(xml::locOf(path, axes), "<axes> is empty (nothing to sweep)");
  return s;
}

}  // namespace gaitapp
