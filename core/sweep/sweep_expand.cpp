#include "core/sweep/sweep_expand.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include <tinyxml2.h>

#include "core/io/xml_util.h"

namespace gaitapp {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

namespace {

std::string resolve(const std::string& studyFile, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return fs::absolute(fs::path(studyFile).parent_path() / p).lexically_normal().string();
}

XMLElement* childOrNew(XMLElement* parent, const char* name) {
  XMLElement* c = parent->FirstChildElement(name);
  return c ? c : parent->InsertNewChildElement(name);
}

void removeChild(XMLElement* parent, const char* name) {
  while (XMLElement* c = parent->FirstChildElement(name)) parent->DeleteChild(c);
}

void setText(XMLElement* e, const std::string& text) {
  e->DeleteChildren();
  e->SetText(text.c_str());
}

// The base study as text with its file paths made absolute and <output> removed, so the
// expanded studies can live in any folder.
std::string portableBase(const std::string& path) {
  XMLDocument doc;
  xml::loadFile(doc, path);
  XMLElement* root = doc.RootElement();
  if (std::string(root->Name()) != "GaitStudy")
    throw InputError(xml::locOf(path, root), "not a gaitapp study (root element must be GaitStudy)");
  if (XMLElement* m = root->FirstChildElement("model")) setText(m, resolve(path, xml::text(m)));
  if (XMLElement* pl = root->FirstChildElement("plugins"))
    for (XMLElement* l = pl->FirstChildElement("library"); l; l = l->NextSiblingElement("library"))
      setText(l, resolve(path, xml::text(l)));
  removeChild(root, "output");
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

// One axis value applied to the study's root element.
void applyValue(const SweepSpec& spec, const SweepAxis& axis, const SweepAxisValue& v, XMLElement* root) {
  using K = SweepAxis::Kind;
  if (axis.kind == K::Muscles) {
    const bool fresh = !root->FirstChildElement("weakness");
    XMLElement* w = childOrNew(root, "weakness");
    setText(childOrNew(w, "muscles"), v.text);
    if (fresh) setText(childOrNew(w, "mode"), "deactivate");
  } else if (axis.kind == K::Model) {
    if (v.text.empty()) removeChild(root, "model");
    else setText(childOrNew(root, "model"), v.text);
  } else if (axis.kind == K::Setting) {
    XMLElement* e = root;
    std::string part;
    std::istringstream is(axis.path);
    while (std::getline(is, part, '/')) e = childOrNew(e, part.c_str());
    setText(e, v.text);
  } else {
    XMLElement* w = root->FirstChildElement("weakness");
    if (!w)
      throw InputError(axis.loc, "the strength axis needs a weakness: the base study " + spec.baseStudyFile +
                                     " has no <weakness> and there is no <weakness> axis");
    // strtod, not stod: a denormal k (4.9e-324) is a value, not an out_of_range exception.
    const double k = std::strtod(v.text.c_str(), nullptr);
    if (axis.continuation) {
      // Continuation: every k optimized with the capacity cap (k = 1 too: the baseline is the
      // objective's optimum at full strength, so the chain starts on the same objective).
      setText(childOrNew(w, "mode"), "weaken");
      setText(childOrNew(w, "strength"), k > 0 ? v.text : sweepNumber(kContinuationZeroStrength));
    } else if (k >= 1) {
      // Full strength: the healthy gait, nothing to optimize.
      removeChild(root, "weakness");
      removeChild(root, "objectives");
      removeChild(root, "optimizer");
    } else if (k > 0) {
      setText(childOrNew(w, "mode"), "weaken");
      setText(childOrNew(w, "strength"), v.text);
    } else {
      setText(childOrNew(w, "mode"), "deactivate");
      removeChild(w, "strength");
    }
  }
}

std::vector<std::string> weaknessPatterns(const XMLElement* root) {
  std::vector<std::string> out;
  if (const XMLElement* w = root->FirstChildElement("weakness"))
    if (const XMLElement* m = w->FirstChildElement("muscles")) {
      std::istringstream ms(xml::text(m));
      for (std::string p; ms >> p;) out.push_back(p);
    }
  return out;
}

// Readable id part of one value: "gmed", "k0.8", "step_length0.55".
std::string slugPart(const SweepAxis& axis, const std::string& label) {
  std::string s;
  if (axis.kind == SweepAxis::Kind::Strength) s = "k";
  if (axis.kind == SweepAxis::Kind::Setting) s = axis.path.substr(axis.path.rfind('/') + 1);
  s += label;
  if (axis.continuation) s += "c";
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return s;
}

}  // namespace

std::string stableHash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string seededStudyXml(const std::string& studyXml, const NamedParameters& p) {
  if (p.empty()) return studyXml;
  XMLDocument doc;
  xml::parseText(doc, studyXml, "a sweep study");
  XMLElement* root = doc.RootElement();
  GAITAPP_DEMAND(root->FirstChildElement("planner") != nullptr, "a study with an optimum p has a planner");
  // A name is the planner's (x_oto, step_length) or, dotted, a pipeline setting's
  // (foot.pitch_to: <pipeline><foot><pitch_to>; docs/study.md, "Variable settings").
  auto split = [](const std::string& name) {
    std::vector<std::string> parts;
    size_t a = 0;
    for (size_t b; (b = name.find('.', a)) != std::string::npos; a = b + 1) parts.push_back(name.substr(a, b - a));
    parts.push_back(name.substr(a));
    return parts;
  };
  for (const auto& [name, value] : p) {
    const std::vector<std::string> parts = split(name);
    XMLElement* owner = root->FirstChildElement(parts.size() > 1 ? "pipeline" : "planner");
    if (!owner) owner = root->InsertNewChildElement("pipeline");
    double v = value;
    // Clamp into the study's own bounds (the planner rejects an initial value outside them).
    const XMLElement* b = owner->FirstChildElement("bounds");
    for (const std::string& part : parts) b = b ? b->FirstChildElement(part.c_str()) : nullptr;
    if (b) {
      double lo = 0, hi = 0;
      if (std::sscanf(xml::text(b).c_str(), "%lf %lf", &lo, &hi) == 2) v = std::min(std::max(v, lo), hi);
    }
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    XMLElement* e = owner;
    for (const std::string& part : parts) e = childOrNew(e, part.c_str());
    setText(e, text);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

NamedParameters finalParameters(const std::optional<StudySummary>& summary) {
  return summary && summary->optimization ? summary->optimization->pFinal : NamedParameters();
}

std::vector<SweepStudy> expandSweep(const SweepSpec& spec) {
  const std::string base = portableBase(spec.baseStudyFile);
  size_t total = 1;
  for (const auto& a : spec.axes) total *= a.values.size();
  if (total > 100000) throw InputError(spec.loc, "the sweep has " + std::to_string(total) + " studies (limit 100000)");
  // The strength axis applies last, so k = 1 can remove a weakness another axis set.
  std::vector<size_t> order;
  for (size_t i = 0; i < spec.axes.size(); ++i)
    if (spec.axes[i].kind != SweepAxis::Kind::Strength) order.push_back(i);
  for (size_t i = 0; i < spec.axes.size(); ++i)
    if (spec.axes[i].kind == SweepAxis::Kind::Strength) order.push_back(i);

  std::vector<SweepStudy> out;
  std::set<std::string> ids;
  for (size_t n = 0; n < total; ++n) {
    // Digits of n in the mixed radix of the axes (last axis fastest).
    std::vector<size_t> digit(spec.axes.size());
    for (size_t rest = n, i = spec.axes.size(); i-- > 0;) {
      digit[i] = rest % spec.axes[i].values.size();
      rest /= spec.axes[i].values.size();
    }
    SweepStudy s;
    s.index = static_cast<int>(n);
    std::string slug, key;
    for (size_t i = 0; i < spec.axes.size(); ++i) {
      const auto& v = spec.axes[i].values[digit[i]];
      s.labels.push_back(v.label);
      slug += (slug.empty() ? "" : "_") + slugPart(spec.axes[i], v.label);
      key += spec.axes[i].name + "=" + v.label + "\n";
      if (spec.axes[i].continuation) key += "continuation=true\n";
    }
    if (slug.size() > 60) slug.resize(60);
    s.id = slug + "-" + stableHash(key).substr(0, 8);
    GAITAPP_DEMAND(ids.insert(s.id).second, "sweep study ids must be unique: " + s.id);

    XMLDocument doc;
    xml::parseText(doc, base, spec.baseStudyFile);
    XMLElement* root = doc.RootElement();
    for (size_t i : order) {
      // The weakened muscles as set before the strength axis applies.
      if (spec.axes[i].kind == SweepAxis::Kind::Strength) s.weakenedPatterns = weaknessPatterns(root);
      applyValue(spec, spec.axes[i], spec.axes[i].values[digit[i]], root);
    }
    if (root->FirstChildElement("weakness")) s.weakenedPatterns = weaknessPatterns(root);
    // Continuation: the previous value of the strength axis, the other axes equal.
    for (size_t i = 0, stride = 1; i < spec.axes.size(); ++i) {
      const size_t a = spec.axes.size() - 1 - i;
      if (spec.axes[a].continuation && digit[a] > 0) s.predecessor = static_cast<int>(n - stride);
      stride *= spec.axes[a].values.size();
    }
    root->SetAttribute("name", (spec.name + "/" + s.id).c_str());
    root->InsertFirstChild(doc.NewComment((" generated by gaitapp sweep from " + spec.file + " ").c_str()));
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    s.studyXml = printer.CStr();
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace gaitapp
