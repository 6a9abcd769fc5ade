#include "core/model/osim_upgrade.h"

#include <sstream>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/io/xml_util.h"

namespace gaitapp {

using tinyxml2::XMLElement;

namespace {

std::vector<XMLElement*> children(XMLElement* e, const char* name = nullptr) {
  std::vector<XMLElement*> out;
  for (XMLElement* c = e->FirstChildElement(name); c; c = c->NextSiblingElement(name)) out.push_back(c);
  return out;
}

XMLElement* addText(tinyxml2::XMLDocument& doc, XMLElement* parent, const char* name, const std::string& text) {
  XMLElement* e = doc.NewElement(name);
  e->SetText(text.c_str());
  parent->InsertEndChild(e);
  return e;
}

std::string childText(const XMLElement* e, const char* name, const std::string& fallback) {
  const XMLElement* c = e->FirstChildElement(name);
  if (!c || !c->GetText()) return fallback;
  std::string t = c->GetText();
  const auto a = t.find_first_not_of(" \t\r\n"), b = t.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? fallback : t.substr(a, b - a + 1);
}

// OpenSim 4 writes the converted joint frames with a default std::ostream (6 significant
// digits: XMLDocument::addPhysicalOffsetFrame30505_30517), so a 3.0 model's joint frames are
// rounded on load; the same rounding keeps gaitapp's model equal to OpenSim's.
std::string sixDigits(const std::string& text) {
  std::istringstream in(text);
  std::ostringstream out;
  double v;
  bool first = true;
  while (in >> v) {
    out << (first ? "" : " ") << v;
    first = false;
  }
  return first ? text : out.str();
}

std::string bodyPath(const std::string& body, const std::string& ground) {
  return body == ground ? "/ground" : "/bodyset/" + body;
}

// Renames element `from` (a child of e) to `to` with its text mapped to a frame path.
void socketFromBody(XMLElement* e, const char* from, const char* to, const std::string& ground) {
  if (XMLElement* b = e->FirstChildElement(from)) {
    std::string name = b->GetText() ? b->GetText() : "";
    const auto first = name.find_first_not_of(" \t\r\n"), last = name.find_last_not_of(" \t\r\n");
    name = first == std::string::npos ? "" : name.substr(first, last - first + 1);
    b->SetName(to);
    b->SetText(bodyPath(name, ground).c_str());
  }
}

// <function><X .../></function> (3.0) -> <X name="function" .../> in place.
void unwrapFunctions(XMLElement* e) {
  for (XMLElement* c : children(e)) {
    if (std::string(c->Name()) == "function" && c->FirstChildElement() && !c->Attribute("name")) {
      XMLElement* inner = c->FirstChildElement();
      inner->SetAttribute("name", "function");
      e->InsertAfterChild(c, inner);
      e->DeleteChild(c);
    } else {
      unwrapFunctions(c);
    }
  }
}

// isDisabled (3.0) -> the 4.0 flag with the opposite meaning.
void disabledToFlag(XMLElement* e, const char* flag) {
  if (XMLElement* d = e->FirstChildElement("isDisabled")) {
    const std::string v = d->GetText() ? d->GetText() : "false";
    d->SetName(flag);
    d->SetText(v.find("true") != std::string::npos ? "false" : "true");
  }
}

// A path point's or marker's 3.0 references as 4.0 sockets, recursively.
void upgradeReferences(XMLElement* e, const std::string& ground) {
  const std::string n = e->Name();
  if (n == "PathPoint" || n == "ConditionalPathPoint" || n == "MovingPathPoint" || n == "Marker") {
    socketFromBody(e, "body", n == "Marker" ? "socket_parent_frame" : "socket_parent_frame", ground);
    if (XMLElement* c = e->FirstChildElement("coordinate")) c->SetName("socket_coordinate");
    for (const char* a : {"x", "y", "z"}) {
      const std::string from = std::string(a) + "_coordinate", to = "socket_" + from;
      if (XMLElement* c = e->FirstChildElement(from.c_str())) c->SetName(to.c_str());
    }
  }
  for (XMLElement* c : children(e)) upgradeReferences(c, ground);
}

}  // namespace

void upgradeOsim30(tinyxml2::XMLDocument& doc, XMLElement* model, const std::string& file) {
  XMLElement* bodySet = model->FirstChildElement("BodySet");
  XMLElement* bodyObjects = bodySet ? bodySet->FirstChildElement("objects") : nullptr;
  // The ground body: the 3.0 BodySet's body without a joint, named "ground" by convention.
  std::string ground = "ground";
  XMLElement* jointSet = doc.NewElement("JointSet");
  XMLElement* jointObjects = doc.NewElement("objects");
  jointSet->InsertEndChild(jointObjects);
  if (bodyObjects) {
    for (XMLElement* b : children(bodyObjects, "Body")) {
      const std::string name = xml::nameAttr(b);
      // Inertia components -> one <inertia>.
      if (b->FirstChildElement("inertia_xx")) {
        std::string in;
        for (const char* k : {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"}) {
          in += (in.empty() ? "" : " ") + childText(b, k, "0");
          if (XMLElement* c = b->FirstChildElement(k)) b->DeleteChild(c);
        }
        addText(doc, b, "inertia", in);
      }
      XMLElement* holder = b->FirstChildElement("Joint");
      XMLElement* joint = holder ? holder->FirstChildElement() : nullptr;
      if (!joint) {
        if (name != ground) continue;
        // Ground: its wrap objects go to <Ground>; the body itself is dropped.
        XMLElement* g = model->FirstChildElement("Ground");
        if (!g) {
          g = doc.NewElement("Ground");
          g->SetAttribute("name", "ground");
          model->InsertFirstChild(g);
        }
        if (XMLElement* ws = b->FirstChildElement("WrapObjectSet")) g->InsertEndChild(ws);
        bodyObjects->DeleteChild(b);
        continue;
      }
      const SourceLoc where = xml::locOf(file, joint);
      if (childText(joint, "reverse", "false").find("true") != std::string::npos)
        throw InputError(where, "joint '" + xml::nameAttr(joint) + "' is reversed (<reverse>true</reverse>); "
                                "reversed OpenSim 3 joints are not supported");
      const std::string parent = childText(joint, "parent_body", "");
      // Older files leave some joints unnamed; OpenSim then names them after their child body.
      if (xml::nameAttr(joint).empty()) joint->SetAttribute("name", (name + "_" + joint->Name()).c_str());
      // Frames on the parent (location_in_parent) and the child (location).
      XMLElement* frames = doc.NewElement("frames");
      auto frame = [&](const std::string& fname, const std::string& on, const char* loc, const char* ori) {
        XMLElement* f = doc.NewElement("PhysicalOffsetFrame");
        f->SetAttribute("name", fname.c_str());
        addText(doc, f, "socket_parent", bodyPath(on, ground));
        addText(doc, f, "translation", sixDigits(childText(joint, loc, "0 0 0")));
        addText(doc, f, "orientation", sixDigits(childText(joint, ori, "0 0 0")));
        frames->InsertEndChild(f);
      };
      frame(parent + "_offset", parent, "location_in_parent", "orientation_in_parent");
      frame(name + "_offset", name, "location", "orientation");
      for (const char* k : {"parent_body", "location_in_parent", "orientation_in_parent", "location", "orientation",
                            "reverse"})
        if (XMLElement* c = joint->FirstChildElement(k)) joint->DeleteChild(c);
      addText(doc, joint, "socket_parent_frame", parent + "_offset");
      addText(doc, joint, "socket_child_frame", name + "_offset");
      joint->InsertEndChild(frames);
      // CoordinateSet/objects -> coordinates.
      if (XMLElement* cs = joint->FirstChildElement("CoordinateSet")) {
        XMLElement* coords = doc.NewElement("coordinates");
        if (XMLElement* objs = cs->FirstChildElement("objects"))
          for (XMLElement* c : children(objs, "Coordinate")) coords->InsertEndChild(c);
        joint->DeleteChild(cs);
        joint->InsertEndChild(coords);
      }
      unwrapFunctions(joint);
      jointObjects->InsertEndChild(joint);
      b->DeleteChild(holder);
    }
  }
  if (bodySet) model->InsertAfterChild(bodySet, jointSet);
  else model->InsertEndChild(jointSet);
  // Forces and constraints: isDisabled; references to bodies and coordinates.
  if (XMLElement* fs = model->FirstChildElement("ForceSet"))
    if (XMLElement* objs = fs->FirstChildElement("objects"))
      for (XMLElement* f : children(objs)) disabledToFlag(f, "appliesForce");
  if (XMLElement* cs = model->FirstChildElement("ConstraintSet"))
    if (XMLElement* objs = cs->FirstChildElement("objects"))
      for (XMLElement* c : children(objs)) disabledToFlag(c, "isEnforced");
  for (const char* set : {"ForceSet", "MarkerSet"})
    if (XMLElement* s = model->FirstChildElement(set)) upgradeReferences(s, ground);
}

}  // namespace gaitapp
