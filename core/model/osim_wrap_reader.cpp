#include "core/model/osim_wrap_reader.h"

#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "core/io/xml_util.h"

namespace gaitapp {

using tinyxml2::XMLElement;

namespace {

const std::map<std::string, WrapKind> kWrapKinds = {{"WrapCylinder", WrapKind::Cylinder},
                                                    {"WrapSphere", WrapKind::Sphere},
                                                    {"WrapEllipsoid", WrapKind::Ellipsoid},
                                                    {"WrapTorus", WrapKind::Torus}};

Eigen::Vector3d vec3(const std::string& file, const XMLElement* e, const char* name) {
  std::vector<double> v = xml::childDoubles(file, e, name, -1);
  if (v.empty()) {
    if (xml::child(e, name)) throw InputError(xml::locOf(file, xml::child(e, name)), "expected 3 numbers, got 0");
    return Eigen::Vector3d::Zero();
  }
  if (v.size() != 3)
    throw InputError(xml::locOf(file, xml::child(e, name)), "expected 3 numbers, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// A length that must be finite and >= 0 (OpenSim rejects negative radii and lengths).
double nonNegative(const std::string& file, const XMLElement* e, const char* name, double fallback,
                   const std::string& what) {
  double v = xml::childDouble(file, e, name, fallback);
  if (!std::isfinite(v) || v < 0)
    throw InputError(xml::locOf(file, xml::child(e, name) ? xml::child(e, name) : e),
                     what + " has " + name + " " + std::to_string(v) + "; it must be >= 0");
  return v;
}

// OpenSim's quadrant names (WrapObject::extendFinalizeFromProperties), normalized to
// "all", "+x", "-x", "+y", "-y", "+z", "-z".
std::string quadrantOf(const std::string& file, const XMLElement* w, const std::string& what) {
  const XMLElement* q = xml::child(w, "quadrant");
  if (!q) return "all";
  std::string t = xml::text(q);
  if (t == "all" || t == "ALL" || t == "All" || t == "Unassigned" || t.empty()) return "all";
  std::string s = t;
  if (s.size() == 1) s = "+" + s;
  if (s.size() == 2 && (s[0] == '+' || s[0] == '-')) {
    char a = static_cast<char>(std::tolower(static_cast<unsigned char>(s[1])));
    if (a == 'x' || a == 'y' || a == 'z') return std::string(1, s[0]) + a;
  }
  throw InputError(xml::locOf(file, q), what + " has quadrant '" + t + "'; expected all, +x, -x, +y, -y, +z or -z");
}

}  // namespace

void readWrapObjectSet(const std::string& file, const XMLElement* set, const std::string& body,
                       std::vector<WrapObjectSpec>& out) {
  for (const XMLElement* w : xml::setObjects(set)) {
    WrapObjectSpec s;
    s.type = w->Name();
    s.name = xml::nameAttr(w);
    s.loc = xml::locOf(file, w);
    s.body = body;
    auto k = kWrapKinds.find(s.type);
    if (k == kWrapKinds.end())
      throw InputError(s.loc, "unknown wrap object type '" + s.type +
                                  "'; supported: WrapCylinder, WrapSphere, WrapEllipsoid, WrapTorus");
    s.kind = k->second;
    if (s.name.empty()) throw InputError(s.loc, s.type + " has no name");
    for (const auto& o : out)
      if (o.name == s.name) throw InputError(s.loc, "duplicate wrap object name '" + s.name + "'");
    const std::string what = s.type + " '" + s.name + "'";
    s.active = xml::childBool(file, w, "active", true);
    s.rotation = vec3(file, w, "xyz_body_rotation");
    s.translation = vec3(file, w, "translation");
    s.quadrant = quadrantOf(file, w, what);
    switch (s.kind) {
      case WrapKind::Cylinder:
        s.radius = nonNegative(file, w, "radius", 1.0, what);
        s.length = nonNegative(file, w, "length", 1.0, what);
        break;
      case WrapKind::Sphere: s.radius = nonNegative(file, w, "radius", 1.0, what); break;
      case WrapKind::Ellipsoid:
        s.dimensions = vec3(file, w, "dimensions");
        if (!xml::child(w, "dimensions")) s.dimensions = Eigen::Vector3d::Ones();
        if (!(s.dimensions.minCoeff() > 0) || !s.dimensions.allFinite())
          throw InputError(s.loc, what + " needs 3 positive dimensions");
        break;
      case WrapKind::Torus:
        s.innerRadius = nonNegative(file, w, "inner_radius", 0.01, what);
        s.outerRadius = nonNegative(file, w, "outer_radius", 0.05, what);
        break;
    }
    out.push_back(std::move(s));
  }
}

std::vector<PathWrapSpec> readPathWrapSet(const std::string& file, const XMLElement* set, const std::string& muscle) {
  static const std::set<std::string> kMethods = {"hybrid", "Hybrid", "HYBRID", "midpoint", "Midpoint",
                                                 "MIDPOINT", "axial", "Axial", "AXIAL", "Unassigned", ""};
  std::vector<PathWrapSpec> out;
  for (const XMLElement* w : xml::setObjects(set)) {
    PathWrapSpec p;
    p.loc = xml::locOf(file, w);
    if (std::string(w->Name()) != "PathWrap")
      throw InputError(p.loc, "unknown element in the PathWrapSet of muscle '" + muscle + "' (expected PathWrap)");
    p.wrapObject = xml::childText(w, "wrap_object");
    if (p.wrapObject.empty()) throw InputError(p.loc, "PathWrap of muscle '" + muscle + "' names no wrap_object");
    std::string m = xml::childText(w, "method", "hybrid");
    if (!kMethods.count(m))
      throw InputError(xml::locOf(file, xml::child(w, "method")),
                       "PathWrap method '" + m + "' is unknown; expected hybrid, midpoint or axial");
    for (auto& c : m) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    p.method = m.empty() || m == "unassigned" ? "hybrid" : m;
    std::vector<double> r = xml::childDoubles(file, w, "range", -1);
    if (!r.empty()) {
      if (r.size() != 2 || r[0] != std::floor(r[0]) || r[1] != std::floor(r[1]))
        throw InputError(xml::locOf(file, xml::child(w, "range")), "PathWrap range must be 2 integers");
      p.rangeStart = static_cast<int>(r[0]);
      p.rangeEnd = static_cast<int>(r[1]);
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace gaitapp
