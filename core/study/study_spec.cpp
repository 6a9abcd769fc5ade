#include "core/study/study_spec.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "core/io/table.h"
#include "core/io/xml_util.h"
#include "core/objective/name_patterns.h"

namespace gaitapp {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

// A second element where one is allowed: "duplicate <name> (first at line N)".
[[noreturn]] void duplicate(const std::string& file, const XMLElement* again, const std::string& name, int firstLine) {
  throw InputError(xml::locOf(file, again),
                   "duplicate <" + name + "> (the first is at line " + std::to_string(firstLine) + ")");
}

// Refuses a repeated child element of e, except those named in `repeatable`.
void rejectRepeatedChildren(const std::string& file, const XMLElement* e, std::initializer_list<const char*> repeatable = {}) {
  std::map<std::string, int> seen;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string name = c->Name();
    bool many = false;
    for (const char* r : repeatable) many = many || name == r;
    if (many) continue;
    auto [it, fresh] = seen.emplace(name, c->GetLineNum());
    if (!fresh) duplicate(file, c, name, it->second);
  }
}

// Settings as dotted keys (foot.apex_time), each with its line; a key given twice is refused.
void flatten(const std::string& file, const XMLElement* e, const std::string& prefix, PropertyMap& out) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    std::string key = prefix + c->Name();
    if (c->FirstChildElement()) {
      flatten(file, c, key + ".", out);
      continue;
    }
    auto [it, fresh] = out.values.emplace(key, PropertyValue{xml::text(c), c->GetLineNum()});
    if (!fresh) duplicate(file, c, key, it->second.line);
  }
}

// The element's location, or the parent's when it is absent.
SourceLoc locOrParent(const std::string& file, const XMLElement* parent, const char* name) {
  const XMLElement* c = xml::child(parent, name);
  return xml::locOf(file, c ? c : parent);
}

// A whole-number setting in [lo, hi] (fallback if absent); checked as a double first, since
// casting an out-of-range double to int is undefined.
int childInt(const std::string& file, const XMLElement* e, const char* name, int fallback, int lo, int hi) {
  const double v = xml::childDouble(file, e, name, fallback);
  if (!(v >= lo && v <= hi && v == std::floor(v)))
    throw InputError(xml::locOf(file, xml::child(e, name)), std::string(name) + " must be a whole number in [" +
                                                               std::to_string(lo) + ", " + std::to_string(hi) +
                                                               "], got " + formatDouble(v));
  return static_cast<int>(v);
}

}  // namespace

StudySpec readStudy(const std::string& path) { return parseStudy(xml::readFile(path), path); }

StudySpec parseStudy(const std::string& xmlText, const std::string& path) {
  tinyxml2::XMLDocument doc;
  xml::parseText(doc, xmlText, path);
  const XMLElement* root = doc.RootElement();
  if (std::string(root->Name()) != "GaitStudy")
    throw InputError(xml::locOf(path, root), "not a gaitapp study (root element must be GaitStudy)");
  xml::requireKnown(path, root, {"model", "output", "plugins", "planner", "sample_rate", "cycles", "static_optimization",
                                 "pipeline", "weakness", "objectives", "optimizer", "reference", "description", "roles"});
  rejectRepeatedChildren(path, root);
  StudySpec s;
  s.file = path;
  s.name = xml::nameAttr(root);
  s.nameLoc = xml::locOf(path, root);
  if (s.name.empty()) s.name = fs::path(path).stem().string();
  s.modelFile = xml::resolvePath(path, xml::childText(root, "model"));
  if (s.modelFile.empty()) s.modelFile = bundledModelPath();
  s.modelLoc = locOrParent(path, root, "model");
  std::error_code ec;  // a symlink loop is an error here, not a filesystem_error
  if (!fs::exists(s.modelFile, ec)) {
    const XMLElement* m = xml::child(root, "model");
    throw InputError(m ? xml::locOf(path, m) : xml::locOf(path, root),
                     "model file '" + s.modelFile + "' does not exist" + (ec ? " (" + ec.message() + ")" : ""));
  }
  s.outputDir = xml::resolvePath(path, xml::childText(root, "output", "out/" + s.name));
  s.outputLoc = xml::child(root, "output") ? xml::locOf(path, xml::child(root, "output")) : SourceLoc{path, 0, ""};
  if (const XMLElement* pl = xml::child(root, "plugins")) {
    xml::requireKnown(path, pl, {"library"});
    rejectRepeatedChildren(path, pl, {"library"});
    for (const XMLElement* l = pl->FirstChildElement("library"); l; l = l->NextSiblingElement("library"))
      s.pluginLibraries.push_back(xml::resolvePath(path, xml::text(l)));
  }
  const XMLElement* planner = xml::requireChild(path, root, "planner");
  s.plannerLoc = xml::locOf(path, planner);
  if (planner->Attribute("type")) s.plannerType = planner->Attribute("type");
  s.planner.loc = s.plannerLoc;
  flatten(path, planner, "", s.planner);
  s.sampleRate = xml::childDouble(path, root, "sample_rate", s.sampleRate);
  s.sampleRateLoc = locOrParent(path, root, "sample_rate");
  if (!(s.sampleRate >= 10 && s.sampleRate <= 2000))
    throw InputError(xml::locOf(path, xml::child(root, "sample_rate")), "sample_rate must be in [10, 2000] Hz");
  s.cycles = childInt(path, root, "cycles", 1, 1, 20);
  s.cyclesLoc = locOrParent(path, root, "cycles");
  s.staticOptimizationLoc = locOrParent(path, root, "static_optimization");
  if (const XMLElement* so = xml::child(root, "static_optimization")) {
    xml::requireKnown(path, so, {"reserve_optimal_force", "reserve_limit_fraction"});
    rejectRepeatedChildren(path, so);
    s.reserveOptimalForce = xml::childDouble(path, so, "reserve_optimal_force", s.reserveOptimalForce);
    s.reserveLimitFraction = xml::childDouble(path, so, "reserve_limit_fraction", s.reserveLimitFraction);
    if (!(s.reserveOptimalForce > 0)) throw InputError(xml::locOf(path, so), "reserve_optimal_force must be > 0");
  }
  if (const XMLElement* p = xml::child(root, "pipeline")) {
    s.pipeline.loc = xml::locOf(path, p);
    flatten(path, p, "", s.pipeline);
  }
  if (const XMLElement* w = xml::child(root, "weakness")) {
    xml::requireKnown(path, w, {"muscles", "mode", "strength"});
    rejectRepeatedChildren(path, w);
    s.hasWeakness = true;
    s.weakness.loc = xml::locOf(path, w);
    std::istringstream is(xml::text(xml::requireChild(path, w, "muscles")));
    std::string pat;
    while (is >> pat) s.weakness.patterns.push_back(pat);
    if (s.weakness.patterns.empty()) throw InputError(s.weakness.loc, "<muscles> names no muscle");
    const std::string mode = xml::childText(w, "mode", "deactivate");
    if (mode != "deactivate" && mode != "weaken")
      throw InputError(xml::locOf(path, xml::child(w, "mode")), "mode must be 'deactivate' or 'weaken', got '" + mode + "'");
    s.weakness.mode = mode == "weaken" ? WeaknessMode::kWeaken : WeaknessMode::kDeactivate;
    s.weakness.strength = xml::childDouble(path, w, "strength", s.weakness.mode == WeaknessMode::kWeaken ? 0.5 : 1.0);
    s.weakness.strengthLoc = locOrParent(path, w, "strength");
    if (!(s.weakness.strength > 0 && s.weakness.strength <= 1))
      throw InputError(s.weakness.strengthLoc, "strength must be in (0, 1], got " + std::to_string(s.weakness.strength));
  }
  if (const XMLElement* os = xml::child(root, "objectives")) {
    xml::requireKnown(path, os, {"objective"});
    rejectRepeatedChildren(path, os, {"objective"});
    for (const XMLElement* o = os->FirstChildElement("objective"); o; o = o->NextSiblingElement("objective")) {
      ObjectiveSpec spec;
      spec.loc = xml::locOf(path, o);
      if (!o->Attribute("type")) throw InputError(spec.loc, "objective has no type attribute");
      spec.type = o->Attribute("type");
      if (o->Attribute("weight")) spec.weight = parseDouble(o->Attribute("weight"), spec.loc);
      // A negative weight would have the optimizer maximize that term.
      if (!(spec.weight >= 0))
        throw InputError(spec.loc, "objective '" + spec.type + "': weight must be >= 0, got " + o->Attribute("weight"));
      spec.properties.loc = spec.loc;
      flatten(path, o, "", spec.properties);
      s.objectives.push_back(spec);
    }
  }
  if (const XMLElement* op = xml::child(root, "optimizer")) {
    xml::requireKnown(path, op, {"max_iterations", "tolerance", "objective_threshold", "finite_difference_step", "threads"});
    rejectRepeatedChildren(path, op);
    s.optimize = true;
    s.optimizer.loc = xml::locOf(path, op);
    s.optimizer.maxIterations = childInt(path, op, "max_iterations", s.optimizer.maxIterations, 0, 100000);
    s.optimizer.tolerance = xml::childDouble(path, op, "tolerance", s.optimizer.tolerance);
    s.optimizer.objectiveThreshold = xml::childDouble(path, op, "objective_threshold", s.optimizer.objectiveThreshold);
    s.optimizer.finiteDifferenceStep = xml::childDouble(path, op, "finite_difference_step", s.optimizer.finiteDifferenceStep);
    s.optimizer.threads = childInt(path, op, "threads", 0, 0, 1024);
  }
  if (const XMLElement* r = xml::child(root, "reference")) {
    xml::requireKnown(path, r, {"motion", "loads", "model", "emg"});
    rejectRepeatedChildren(path, r);
    s.reference.present = true;
    s.reference.loc = xml::locOf(path, r);
    // Each file given must exist (named at its element).
    auto file = [&](const char* name, bool required) {
      const XMLElement* e = required ? xml::requireChild(path, r, name) : xml::child(r, name);
      if (!e) return std::string();
      const std::string f = xml::resolvePath(path, xml::text(e));
      std::error_code ec;
      if (xml::text(e).empty() || !fs::is_regular_file(f, ec))
        throw InputError(xml::locOf(path, e), std::string(name) + " file '" + f + "' does not exist");
      return f;
    };
    s.reference.motionFile = file("motion", true);
    s.reference.loadsFile = file("loads", true);
    s.reference.modelFile = file("model", false);
    s.reference.emgFile = file("emg", false);
  }
  if (const XMLElement* r = xml::child(root, "roles")) {
    xml::requireKnown(path, r, {"pelvis", "torso", "driven", "panel"});
    rejectRepeatedChildren(path, r, {"panel"});
    RoleDeclarations& d = s.roles;
    auto name = [&](const char* tag, std::string& value, SourceLoc& loc) {
      if (const XMLElement* e = xml::child(r, tag)) {
        loc = xml::locOf(path, e);
        value = xml::text(e);
        if (value.empty()) throw InputError(loc, std::string("<") + tag + "> names no body");
      }
    };
    name("pelvis", d.pelvis, d.pelvisLoc);
    name("torso", d.torso, d.torsoLoc);
    if (const XMLElement* e = xml::child(r, "driven")) {
      d.drivenLoc = xml::locOf(path, e);
      d.driven = splitWords(xml::text(e));
      if (d.driven.empty()) throw InputError(d.drivenLoc, "<driven> names no coordinate");
    }
    for (const XMLElement* e = r->FirstChildElement("panel"); e; e = e->NextSiblingElement("panel")) {
      const SourceLoc loc = xml::locOf(path, e);
      MusclePanel p{e->Attribute("label") ? e->Attribute("label") : "", splitWords(xml::text(e))};
      if (p.label.empty()) throw InputError(loc, "<panel> has no label attribute");
      if (p.muscles.empty()) throw InputError(loc, "<panel label=\"" + p.label + "\"> names no muscle");
      d.panels.push_back(std::move(p));
      d.panelLocs.push_back(loc);
    }
  }
  return s;
}

}  // namespace gaitapp
