#include "core/io/external_loads.h"

#include <cstring>
#include <filesystem>

#include "core/common/properties.h"
#include "core/io/xml_util.h"

namespace fs = std::filesystem;

namespace gaitapp {

namespace {

// Fills the x/y/z columns of `identifier`; a missing column names the XML element.
void resolveColumns(const Table& data, const std::string& identifier, int cols[3], const SourceLoc& loc,
                    const std::string& what) {
  if (identifier.empty()) return;
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    std::string label = identifier + axes[k];
    cols[k] = data.findColumn(label);
    if (cols[k] < 0) {
      try {
        data.columnIndex(label);
      } catch (const InputError& e) {
        throw InputError(loc, what + " column '" + label + "' not found: " + e.message());
      }
    }
  }
}

bool isDisabled(const tinyxml2::XMLElement* e, const std::string& file) {
  std::string d = xml::childText(e, "isDisabled");
  if (!d.empty() && parseBool(d, xml::locOf(file, xml::child(e, "isDisabled")))) return true;
  std::string a = xml::childText(e, "appliesForce");
  return !a.empty() && !parseBool(a, xml::locOf(file, xml::child(e, "appliesForce")));
}

}  // namespace

ExternalLoadsSpec readExternalLoads(const std::string& xmlPath) {
  return parseExternalLoads(xml::readFile(xmlPath), xmlPath);
}

ExternalLoadsSpec parseExternalLoads(const std::string& xmlText, const std::string& xmlPath) {
  tinyxml2::XMLDocument doc;
  xml::parseText(doc, xmlText, xmlPath);
  const tinyxml2::XMLElement* root = doc.RootElement();
  const tinyxml2::XMLElement* loads =
      (root && std::strcmp(root->Name(), "ExternalLoads") == 0) ? root : xml::findDescendant(root, "ExternalLoads");
  if (!loads) throw InputError(SourceLoc{xmlPath, root ? root->GetLineNum() : 0, ""}, "no <ExternalLoads> element");
  ExternalLoadsSpec spec;
  spec.name = loads->Attribute("name") ? loads->Attribute("name") : "";
  // The data file, relative to the XML's folder.
  std::string datafile = xml::childText(loads, "datafile");
  if (datafile.empty() || datafile == "Unassigned") {
    throw InputError(xml::locOf(xmlPath, loads), "no <datafile> given");
  }
  fs::path dp(datafile);
  if (dp.is_relative()) dp = fs::path(xmlPath).parent_path() / dp;
  spec.datafile = dp.string();
  const SourceLoc dataLoc = xml::locOf(xmlPath, xml::child(loads, "datafile"));
  std::error_code ec;
  if (!fs::exists(dp, ec))
    throw InputError(dataLoc, "data file '" + datafile + "' does not exist (looked for " + spec.datafile + ")");
  if (!fs::is_regular_file(dp, ec))
    throw InputError(dataLoc, "data file '" + datafile + "' is not a regular file (" + spec.datafile + ")");
  spec.data = readStorage(spec.datafile);
  if (spec.data.nrow() == 0) throw InputError(dataLoc, "data file '" + datafile + "' has no data rows");
  requireTimeSeries(spec.data, 1, "ExternalLoads data");
  spec.dataSecondDerivs = naturalCubicSecondDerivs(spec.data);
  // Each ExternalForce under <objects>.
  const tinyxml2::XMLElement* objects = xml::child(loads, "objects");
  for (const tinyxml2::XMLElement* e = objects ? objects->FirstChildElement() : nullptr; e; e = e->NextSiblingElement()) {
    SourceLoc loc = xml::locOf(xmlPath, e);
    if (std::strcmp(e->Name(), "ExternalForce") != 0) {
      throw InputError(loc, "unsupported element in ExternalLoads (expected ExternalForce)");
    }
    if (isDisabled(e, xmlPath)) continue;
    ExternalForceSpec f;
    f.loc = loc;
    f.name = e->Attribute("name") ? e->Attribute("name") : "";
    f.appliedToBody = xml::childText(e, "applied_to_body", xml::childText(e, "socket_applied_to_body"));
    f.forceExpressedInBody = xml::childText(e, "force_expressed_in_body", "ground");
    f.pointExpressedInBody = xml::childText(e, "point_expressed_in_body", "ground");
    f.forceIdentifier = xml::childText(e, "force_identifier");
    f.pointIdentifier = xml::childText(e, "point_identifier");
    f.torqueIdentifier = xml::childText(e, "torque_identifier");
    f.dataSourceName = xml::childText(e, "data_source_name");
    if (f.appliedToBody.empty()) throw InputError(loc, "ExternalForce '" + f.name + "' has no <applied_to_body>");
    if (f.forceIdentifier.empty() && f.torqueIdentifier.empty()) {
      throw InputError(loc, "ExternalForce '" + f.name + "' has neither <force_identifier> nor <torque_identifier>");
    }
    resolveColumns(spec.data, f.forceIdentifier, f.forceColumns, loc, "force");
    resolveColumns(spec.data, f.pointIdentifier, f.pointColumns, loc, "point");
    resolveColumns(spec.data, f.torqueIdentifier, f.torqueColumns, loc, "torque");
    spec.forces.push_back(f);
  }
  return spec;
}

void sampleExternalLoads(const ExternalLoadsSpec& spec, double t, std::vector<ExternalForceSample>& out,
                         Eigen::VectorXd& work) {
  out.resize(spec.forces.size());
  GAITAPP_DEMAND(spec.data.nrow() >= 1, "external load data is empty");
  GAITAPP_DEMAND(spec.dataSecondDerivs.rows() == spec.data.nrow(), "spline of external load data missing");
  work.resize(spec.data.ncol());
  interpolateCubic(spec.data, spec.dataSecondDerivs, t, work);
  auto value = [&](int col) { return col < 0 ? 0.0 : work[col]; };
  for (size_t i = 0; i < spec.forces.size(); ++i) {
    const ExternalForceSpec& f = spec.forces[i];
    for (int a = 0; a < 3; ++a) {
      out[i].force[a] = value(f.forceColumns[a]);
      out[i].point[a] = value(f.pointColumns[a]);
      out[i].torque[a] = value(f.torqueColumns[a]);
    }
  }
}

}  // namespace gaitapp
