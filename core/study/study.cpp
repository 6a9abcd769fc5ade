#include "core/study/study.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/io/table.h"
#include "core/io/xml_util.h"

namespace gaitapp {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

void flatten(const XMLElement* e, const std::string& prefix, PropertyMap& out) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    std::string key = prefix + c->Name();
    if (c->FirstChildElement()) flatten(c, key + ".", out);
    else out.values[key] = PropertyValue{xml::text(c), c->GetLineNum()};
  }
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

std::string bundledModelPath() {
#ifdef GAITAPP_SOURCE_DIR_FOR_MODELS
  return std::string(GAITAPP_SOURCE_DIR_FOR_MODELS) + "/models/osim/komura2004_29dof86.osim";
#else
  return "models/osim/komura2004_29dof86.osim";
#endif
}

StudySpec readStudy(const std::string& path) { return parseStudy(xml::readFile(path), path); }

StudySpec parseStudy(const std::string& xmlText, const std::string& path) {
  tinyxml2::XMLDocument doc;
  xml::parseText(doc, xmlText, path);
  const XMLElement* root = doc.RootElement();
  if (std::string(root->Name()) != "GaitStudy")
    throw InputError(xml::locOf(path, root), "not a gaitapp study (root element must be GaitStudy)");
  xml::requireKnown(path, root, {"model", "output", "plugins", "planner", "sample_rate", "cycles", "static_optimization",
                                 "pipeline", "weakness", "objectives", "optimizer", "description"});
  StudySpec s;
  s.file = path;
  s.name = xml::nameAttr(root);
  if (s.name.empty()) s.name = fs::path(path).stem().string();
  s.modelFile = xml::resolvePath(path, xml::childText(root, "model"));
  if (s.modelFile.empty()) s.modelFile = bundledModelPath();
  if (!fs::exists(s.modelFile)) {
    const XMLElement* m = xml::child(root, "model");
    throw InputError(m ? xml::locOf(path, m) : xml::locOf(path, root), "model file '" + s.modelFile + "' does not exist");
  }
  s.outputDir = xml::resolvePath(path, xml::childText(root, "output", "out/" + s.name));
  s.outputLoc = xml::child(root, "output") ? xml::locOf(path, xml::child(root, "output")) : SourceLoc{path, 0, ""};
  if (const XMLElement* pl = xml::child(root, "plugins")) {
    xml::requireKnown(path, pl, {"library"});
    for (const XMLElement* l = pl->FirstChildElement("library"); l; l = l->NextSiblingElement("library"))
      s.pluginLibraries.push_back(xml::resolvePath(path, xml::text(l)));
  }
  const XMLElement* planner = xml::requireChild(path, root, "planner");
  s.plannerLoc = xml::locOf(path, planner);
  if (planner->Attribute("type")) s.plannerType = planner->Attribute("type");
  s.planner.loc = s.plannerLoc;
  flatten(planner, "", s.planner);
  s.sampleRate = xml::childDouble(path, root, "sample_rate", s.sampleRate);
  if (!(s.sampleRate >= 10 && s.sampleRate <= 2000))
    throw InputError(xml::locOf(path, xml::child(root, "sample_rate")), "sample_rate must be in [10, 2000] Hz");
  s.cycles = childInt(path, root, "cycles", 1, 1, 20);
  if (const XMLElement* so = xml::child(root, "static_optimization")) {
    xml::requireKnown(path, so, {"reserve_optimal_force", "reserve_limit_fraction"});
    s.reserveOptimalForce = xml::childDouble(path, so, "reserve_optimal_force", s.reserveOptimalForce);
    s.reserveLimitFraction = xml::childDouble(path, so, "reserve_limit_fraction", s.reserveLimitFraction);
    if (!(s.reserveOptimalForce > 0)) throw InputError(xml::locOf(path, so), "reserve_optimal_force must be > 0");
  }
  if (const XMLElement* p = xml::child(root, "pipeline")) {
    s.pipeline.loc = xml::locOf(path, p);
    flatten(p, "", s.pipeline);
  }
  if (const XMLElement* w = xml::child(root, "weakness")) {
    xml::requireKnown(path, w, {"muscles", "mode", "strength"});
    s.hasWeakness = true;
    s.weakness.loc = xml::locOf(path, w);
    std::istringstream is(xml::text(xml::requireChild(path, w, "muscles")));
    std::string pat;
    while (is >> pat) s.weakness.patterns.push_back(pat);
    if (s.weakness.patterns.empty()) throw InputError(s.weakness.loc, "<muscles> names no muscle");
    s.weakness.mode = xml::childText(w, "mode", "deactivate");
    if (s.weakness.mode != "deactivate" && s.weakness.mode != "weaken")
      throw InputError(xml::locOf(path, xml::child(w, "mode")), "mode must be 'deactivate' or 'weaken', got '" + s.weakness.mode + "'");
    s.weakness.strength = xml::childDouble(path, w, "strength", s.weakness.mode == "weaken" ? 0.5 : 1.0);
    if (!(s.weakness.strength > 0 && s.weakness.strength <= 1))
      throw InputError(xml::locOf(path, xml::child(w, "strength") ? xml::child(w, "strength") : w),
                       "strength must be in (0, 1], got " + std::to_string(s.weakness.strength));
  }
  if (const XMLElement* os = xml::child(root, "objectives")) {
    xml::requireKnown(path, os, {"objective"});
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
      flatten(o, "", spec.properties);
      s.objectives.push_back(spec);
    }
  }
  if (const XMLElement* op = xml::child(root, "optimizer")) {
    xml::requireKnown(path, op, {"max_iterations", "tolerance", "objective_threshold", "finite_difference_step", "threads"});
    s.optimize = true;
    s.optimizer.loc = xml::locOf(path, op);
    s.optimizer.maxIterations = childInt(path, op, "max_iterations", s.optimizer.maxIterations, 0, 100000);
    s.optimizer.tolerance = xml::childDouble(path, op, "tolerance", s.optimizer.tolerance);
    s.optimizer.objectiveThreshold = xml::childDouble(path, op, "objective_threshold", s.optimizer.objectiveThreshold);
    s.optimizer.finiteDifferenceStep = xml::childDouble(path, op, "finite_difference_step", s.optimizer.finiteDifferenceStep);
    s.optimizer.threads = childInt(path, op, "threads", 0, 0, 1024);
  }
  return s;
}

}  // namespace gaitapp
