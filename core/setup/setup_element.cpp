#include "core/setup/setup_element.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/io/xml_util.h"

namespace gaitapp {

namespace {
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

void loadSetup(const std::string& path, SetupDocument& out) {
  out.file = path;
  out.folder = std::filesystem::path(path).parent_path().string();
  xml::loadFile(out.doc, path);
  const tinyxml2::XMLElement* root = out.doc.RootElement();
  if (std::string(root->Name()) != "OpenSimDocument")
    throw InputError(xml::locOf(path, root), "not an OpenSim setup file (root element must be OpenSimDocument)");
  out.tool = root->FirstChildElement();
  if (!out.tool) throw InputError(xml::locOf(path, root), "OpenSimDocument holds no tool");
  if (out.tool->NextSiblingElement())
    throw InputError(xml::locOf(path, out.tool->NextSiblingElement()), "a setup file holds one tool; this is a second");
}

SetupElement::SetupElement(const std::string& file, const tinyxml2::XMLElement* e) : file_(file), e_(e) {}

SourceLoc SetupElement::loc() const { return xml::locOf(file_, e_); }

SourceLoc SetupElement::locOf(const char* child) const {
  const tinyxml2::XMLElement* c = e_->FirstChildElement(child);
  return xml::locOf(file_, c ? c : e_);
}

bool SetupElement::has(const char* name) const { return e_->FirstChildElement(name) != nullptr; }

const tinyxml2::XMLElement* SetupElement::find(const char* name) {
  const tinyxml2::XMLElement* c = e_->FirstChildElement(name);
  if (c && c->NextSiblingElement(name))
    throw InputError(xml::locOf(file_, c->NextSiblingElement(name)), std::string("<") + name + "> is given twice");
  if (c) used_.insert(c);
  return c;
}

std::string SetupElement::text(const char* name, const std::string& fallback) {
  const tinyxml2::XMLElement* c = find(name);
  if (!c) return fallback;
  std::string t = xml::text(c);
  return t == "Unassigned" ? "" : t;
}

double SetupElement::number(const char* name, double fallback, bool allowInfinite) {
  const tinyxml2::XMLElement* c = find(name);
  if (!c) return fallback;
  const std::string t = lower(xml::text(c));
  if (t.empty()) return fallback;
  if (allowInfinite && (t == "inf" || t == "infinity" || t == "+inf" || t == "+infinity")) return HUGE_VAL;
  if (allowInfinite && (t == "-inf" || t == "-infinity")) return -HUGE_VAL;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0' || !std::isfinite(v))
    throw InputError(xml::locOf(file_, c), "expected a finite number, got '" + xml::text(c) + "'");
  return v;
}

std::vector<double> SetupElement::numbers(const char* name, int n) {
  const tinyxml2::XMLElement* c = find(name);
  if (!c) return {};
  std::istringstream is(lower(xml::text(c)));
  std::vector<double> out;
  std::string tok;
  while (is >> tok) {
    if (tok == "infinity" || tok == "inf") { out.push_back(HUGE_VAL); continue; }
    if (tok == "-infinity" || tok == "-inf") { out.push_back(-HUGE_VAL); continue; }
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || std::isnan(v))
      throw InputError(xml::locOf(file_, c), "expected numbers, got '" + tok + "'");
    out.push_back(v);
  }
  if (n >= 0 && static_cast<int>(out.size()) != n)
    throw InputError(xml::locOf(file_, c), "expected " + std::to_string(n) + " numbers, got " + std::to_string(out.size()));
  return out;
}

bool SetupElement::flag(const char* name, bool fallback) {
  const tinyxml2::XMLElement* c = find(name);
  if (!c) return fallback;
  const std::string t = lower(xml::text(c));
  if (t.empty()) return fallback;
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  throw InputError(xml::locOf(file_, c), "expected true or false, got '" + xml::text(c) + "'");
}

std::vector<std::string> SetupElement::names(const char* name) {
  std::istringstream is(text(name));
  std::vector<std::string> out;
  std::string s;
  while (is >> s) out.push_back(s);
  return out;
}

const tinyxml2::XMLElement* SetupElement::child(const char* name) { return find(name); }

void SetupElement::noEffect(const char* name) {
  for (const tinyxml2::XMLElement* c = e_->FirstChildElement(name); c; c = c->NextSiblingElement(name)) used_.insert(c);
}

void SetupElement::refuseUnless(const char* name, const std::vector<std::string>& allowed, const std::string& why) {
  const tinyxml2::XMLElement* c = find(name);
  if (!c) return;
  std::string t = lower(xml::text(c));
  if (t == "unassigned") t.clear();
  for (const auto& a : allowed)
    if (t == lower(a)) return;
  throw InputError(xml::locOf(file_, c), std::string("<") + name + "> '" + xml::text(c) + "' is not supported: " + why);
}

void SetupElement::finish() const {
  for (const tinyxml2::XMLElement* c = e_->FirstChildElement(); c; c = c->NextSiblingElement())
    if (!used_.count(c))
      throw InputError(xml::locOf(file_, c), std::string("element <") + c->Name() + "> of <" + e_->Name() +
                                                 "> is not supported by gaitapp run-tool (docs/run_tool.md)");
}

ToolPaths readToolPaths(const SetupDocument& doc, SetupElement& t) {
  ToolPaths p;
  const std::string inputDir = setupPath(doc.folder, t.text("input_directory"));
  p.inputs = inputDir.empty() ? doc.folder : inputDir;
  p.modelLoc = t.locOf("model_file");
  p.modelFile = setupPath(doc.folder, t.text("model_file"));
  p.resultsDirectory = setupPath(doc.folder, t.text("results_directory", "."));
  if (p.resultsDirectory.empty()) p.resultsDirectory = doc.folder.empty() ? "." : doc.folder;
  return p;
}

std::string toolModelFile(const ToolPaths& paths, const std::string& modelOverride) {
  const std::string f = modelOverride.empty() ? paths.modelFile : modelOverride;
  if (f.empty()) throw InputError(paths.modelLoc, "the setup names no model_file (give --model)");
  return f;
}

std::string setupPath(const std::string& folder, const std::string& p) {
  if (p.empty()) return p;
  std::filesystem::path path(p);
  if (path.is_absolute() || folder.empty()) return p;
  return (std::filesystem::path(folder) / path).lexically_normal().string();
}

}  // namespace gaitapp
