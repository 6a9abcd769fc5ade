#include "core/gait/gait_outputs.h"

#include <cmath>
#include <filesystem>

#include <tinyxml2.h>

#include "core/io/atomic_file.h"
#include "core/io/table.h"
#include "core/kinematics/foot_trajectory.h"

namespace gaitapp {

namespace {
Table timeTable(const GaitResult& r, const std::string& name) {
  Table t;
  t.name = name;
  t.time = r.motion.time;
  t.header["inDegrees"] = "no";
  return t;
}

void addColumns(Table& t, const std::vector<std::string>& labels, const Eigen::MatrixXd& m) {
  const int c0 = t.ncol();
  t.labels.insert(t.labels.end(), labels.begin(), labels.end());
  t.data.conservativeResize(m.rows(), c0 + m.cols());
  t.data.rightCols(m.cols()) = m;
}
// grf.mot and external_loads.xml: the ground reaction as OpenSim's ExternalLoads, one
// ExternalForce per foot body (calcn_r, toes_r, calcn_l, toes_l) with the force, its centre
// of pressure and the torque about it, all in ground (docs/gait_pipeline.md, "Outputs").
void writeExternalLoads(const Model& model, const GaitResult& r, const OutputDir& out) {
  Table grf = timeTable(r, "ground reaction");
  std::vector<std::string> bodies;
  const char* side[2] = {"r", "l"};
  for (int s = 0; s < 2; ++s) {
    const FootGeometry g = footGeometryFromModel(model, side[s]);
    const int index[2] = {g.body, g.toes};
    for (int b = 0; b < 2; ++b) {
      const std::string& name = model.bodies()[index[b]].name;
      bodies.push_back(name);
      const BodyWrenches& w = r.feet[s].bodies[b];
      addColumns(grf, {name + "_force_vx", name + "_force_vy", name + "_force_vz"}, w.force);
      addColumns(grf, {name + "_force_px", name + "_force_py", name + "_force_pz"}, w.point);
      addColumns(grf, {name + "_torque_x", name + "_torque_y", name + "_torque_z"}, w.torque);
    }
  }
  writeStorage(grf, out.file("grf.mot"));

  tinyxml2::XMLPrinter x;
  x.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\"");
  x.OpenElement("OpenSimDocument");
  x.PushAttribute("Version", "40000");
  x.OpenElement("ExternalLoads");
  x.PushAttribute("name", "ground_reaction");
  x.OpenElement("objects");
  auto leaf = [&](const char* tag, const std::string& text) {
    x.OpenElement(tag);
    x.PushText(text.c_str());
    x.CloseElement();
  };
  for (const std::string& b : bodies) {
    x.OpenElement("ExternalForce");
    x.PushAttribute("name", b.c_str());
    leaf("applied_to_body", b);
    leaf("force_expressed_in_body", "ground");
    leaf("point_expressed_in_body", "ground");
    leaf("force_identifier", b + "_force_v");
    leaf("point_identifier", b + "_force_p");
    leaf("torque_identifier", b + "_torque_");
    leaf("data_source_name", "grf.mot");
    x.CloseElement();
  }
  x.CloseElement();  // objects
  x.OpenElement("groups");
  x.CloseElement();
  leaf("datafile", "grf.mot");
  x.CloseElement();  // ExternalLoads
  x.CloseElement();  // OpenSimDocument
  writeTextAtomically(out.file("external_loads.xml"), x.CStr());
}
}  // namespace

void writeGaitFiles(const Model& model, const GaitResult& r, const std::string& dir) {
  OutputDir out(dir);
  // motion.mot: coordinates in degrees (rotational) as OpenSim writes motions.
  Table mot = timeTable(r, "Coordinates");
  mot.header["inDegrees"] = "yes";
  Eigen::MatrixXd q = r.motion.q;
  for (int c = 0; c < model.ncoord(); ++c)
    if (model.coordinates()[c].motionType == MotionType::Rotational) q.col(c) *= 180.0 / M_PI;
  addColumns(mot, r.motion.coordinates, q);
  writeStorage(mot, out.file("motion.mot"));

  Table com = timeTable(r, "COG, ZMP and ground reaction");
  addColumns(com, {"cog_x", "cog_y", "cog_z"}, r.cog);
  addColumns(com, {"cog_plan_x", "cog_plan_y", "cog_plan_z"}, r.cogPlan);
  addColumns(com, {"zmp_x", "zmp_y", "zmp_z"}, r.zmpPlan);
  const char* side[2] = {"r", "l"};
  for (int s = 0; s < 2; ++s) {
    std::string p = std::string("grf_") + side[s] + "_";
    addColumns(com, {p + "fx", p + "fy", p + "fz"}, r.feet[s].force);
    addColumns(com, {p + "cop_x", p + "cop_y", p + "cop_z"}, r.feet[s].cop);
    addColumns(com, {p + "free_moment"}, r.feet[s].freeMoment);
  }
  writeStorage(com, out.file("com.sto"));
  writeExternalLoads(model, r, out);

  Table am = timeTable(r, "Angular momentum about the COG (kg m^2/s)");
  addColumns(am, {"L_x", "L_y", "L_z"}, r.angMom);
  addColumns(am, {"L_plan_x", "L_plan_y", "L_plan_z"}, r.angMomPlan);
  addColumns(am, {"thorax_tilt"}, r.thoraxTilt);
  writeStorage(am, out.file("angular_momentum.sto"));

  Table tau = timeTable(r, "Joint torques");
  std::vector<std::string> labels;
  for (const auto& ci : model.coordinates())
    labels.push_back(ci.name + (ci.motionType == MotionType::Rotational ? "_moment" : "_force"));
  addColumns(tau, labels, r.tau);
  std::vector<std::string> reserves;
  for (const auto& c : r.drivenCoordinates) reserves.push_back("reserve_" + c);
  addColumns(tau, reserves, r.reserve);
  writeStorage(tau, out.file("joint_torques.sto"));

  Table f = timeTable(r, "Muscle forces (N)");
  addColumns(f, r.muscleNames, r.muscleForce);
  writeStorage(f, out.file("muscle_forces.sto"));
  Table a = timeTable(r, "Muscle activations");
  addColumns(a, r.muscleNames, r.activation);
  writeStorage(a, out.file("activations.sto"));
}

}  // namespace gaitapp
