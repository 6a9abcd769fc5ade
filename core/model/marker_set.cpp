#include "core/model/marker_set.h"

#include <set>

#include "core/io/xml_util.h"

namespace gaitapp {

std::vector<MarkerSpec> readMarkerSet(const std::string& file, const tinyxml2::XMLElement* set,
                                      const FrameResolver& resolve) {
  std::vector<MarkerSpec> out;
  std::set<std::string> names;
  for (const tinyxml2::XMLElement* e : xml::setObjects(set)) {
    MarkerSpec m;
    m.loc = xml::locOf(file, e);
    if (std::string(e->Name()) != "Marker") throw InputError(m.loc, "unknown element in MarkerSet (expected Marker)");
    m.name = xml::nameAttr(e);
    if (m.name.empty()) throw InputError(m.loc, "Marker has no name");
    if (!names.insert(m.name).second) throw InputError(m.loc, "duplicate marker name '" + m.name + "'");
    xml::requireKnown(file, e, {"socket_parent_frame", "location", "fixed", "attached_geometry", "Appearance"});
    const tinyxml2::XMLElement* pf = xml::requireChild(file, e, "socket_parent_frame");
    m.frame = resolve(xml::text(pf), xml::locOf(file, pf));
    std::vector<double> v = xml::childDoubles(file, e, "location", -1);
    if (!v.empty() && v.size() != 3)
      throw InputError(xml::locOf(file, xml::child(e, "location")),
                       "expected 3 numbers, got " + std::to_string(v.size()));
    if (v.size() == 3) m.location = Eigen::Vector3d(v[0], v[1], v[2]);
    m.fixed = xml::childBool(file, e, "fixed", false);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace gaitapp
