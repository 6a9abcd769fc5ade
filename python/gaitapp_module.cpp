// The `gaitapp._gaitapp` extension: models, muscle geometry at poses, inverse dynamics and
// static optimization over a motion, and OpenSim storage files, with numpy arrays in and out.
// Errors become Python exceptions (InputError -> ValueError, NumericalError -> ArithmeticError).
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/common/error.h"
#include "core/common/registry.h"
#include "core/common/version.h"
#include "core/dynamics/kinematics_input.h"
#include "core/dynamics/motion_dynamics.h"
#include "core/io/actuator_set.h"
#include "core/io/table.h"
#include "core/model/model.h"
#include "core/model/model_data.h"
#include "core/muscle/muscle_paths.h"
#include "core/setup/tool_output.h"
#include "core/so/static_optimization.h"
#include "plugins/builtin/register_builtins.h"

namespace py = pybind11;
using namespace gaitapp;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

const Registry& registry() {
  static Registry r = [] {
    Registry reg;
    registerBuiltins(reg);
    return reg;
  }();
  return r;
}

Array toNumpy(const Eigen::MatrixXd& m) {
  Array out({m.rows(), m.cols()});
  auto w = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return out;
}
Array toNumpy(const Eigen::VectorXd& v) {
  Array out(std::vector<ssize_t>{static_cast<ssize_t>(v.size())});
  auto w = out.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < v.size(); ++i) w(i) = v[i];
  return out;
}

// Poses: (n, ncoord) or (ncoord,) in coordinate order.
Eigen::MatrixXd poses(const Model& model, const Array& a) {
  if (a.ndim() != 1 && a.ndim() != 2) throw py::value_error("poses must be a 1-D or 2-D array");
  const ssize_t n = a.ndim() == 1 ? 1 : a.shape(0), nc = a.ndim() == 1 ? a.shape(0) : a.shape(1);
  if (nc != model.ncoord())
    throw py::value_error("poses have " + std::to_string(nc) + " columns; the model has " +
                          std::to_string(model.ncoord()) + " coordinates (Model.coordinates)");
  Eigen::MatrixXd q(n, nc);
  const double* p = a.data();
  for (ssize_t i = 0; i < n; ++i)
    for (ssize_t j = 0; j < nc; ++j) q(i, j) = p[i * nc + j];
  return q;
}

struct PyModel {
  std::shared_ptr<const Model> model;
};

// Lengths (n, nmuscle) and moment arms (n, nmuscle, ncoord) at poses.
py::tuple geometry(const PyModel& m, const Array& a) {
  const Model& model = *m.model;
  const Eigen::MatrixXd q = poses(model, a);
  ModelData data(model);
  PathData paths(model);
  Eigen::MatrixXd lengths(q.rows(), model.nmuscle());
  py::array_t<double> arms({static_cast<ssize_t>(q.rows()), static_cast<ssize_t>(model.nmuscle()),
                            static_cast<ssize_t>(model.ncoord())});
  auto w = arms.mutable_unchecked<3>();
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    setCoordinates(model, data, q.row(i).transpose());
    computeMusclePaths(model, data, paths);
    lengths.row(i) = paths.length.transpose();
    for (int k = 0; k < model.nmuscle(); ++k)
      for (int c = 0; c < model.ncoord(); ++c) w(i, k, c) = paths.momentArm(k, c);
  }
  return py::make_tuple(toNumpy(lengths), arms);
}

TrialInputs& trial(const Model& model, const std::string& coordinates, const std::string& loads, double lowpass,
                   double start, double end, TrialInputs& in) {
  readTrialInputs(model, coordinates, lowpass, start, end, loads, in);
  return in;
}

py::dict inverseDynamicsPy(const PyModel& m, const std::string& coordinates, const std::string& loads, double lowpass,
                           double start, double end) {
  TrialInputs in;
  trial(*m.model, coordinates, loads, lowpass, start, end, in);
  py::dict d;
  d["time"] = toNumpy(in.motion.time);
  d["q"] = toNumpy(in.motion.q);
  d["tau"] = toNumpy(inverseDynamicsOverMotion(*m.model, in.motion, in.loadsOrNull()));
  return d;
}

py::dict staticOptimizationPy(const PyModel& m, const std::string& coordinates, const std::string& loads,
                              const std::string& actuators, double lowpass, double start, double end, double exponent,
                              const std::string& tendon) {
  if (tendon != "rigid" && tendon != "compliant")
    throw InputError("static_optimization: tendon must be 'rigid' or 'compliant', got '" + tendon + "'");
  TrialInputs in;
  trial(*m.model, coordinates, loads, lowpass, start, end, in);
  std::vector<BoundActuator> acts;
  if (!actuators.empty()) acts = bindActuators(*m.model, readActuatorSet(actuators));
  SoOptions so;
  so.activationExponent = exponent;
  so.tendon = tendon == "compliant" ? SoTendon::Compliant : SoTendon::Rigid;
  SoResult r = runStaticOptimization(*m.model, in.motion, in.loadsOrNull(), acts, so);
  py::dict d;
  d["time"] = toNumpy(r.time);
  d["muscles"] = r.muscleNames;
  d["actuators"] = r.actuatorNames;
  d["activation"] = toNumpy(r.activation);
  d["force"] = toNumpy(r.force);
  d["tau"] = toNumpy(r.tau);
  std::vector<std::string> issues;
  for (const auto& i : r.issues) issues.push_back(i.describe());
  d["infeasible"] = issues;
  return d;
}

py::dict readStoragePy(const std::string& path) {
  Table t = readStorage(path);
  py::dict d;
  d["name"] = t.name;
  d["time"] = toNumpy(t.time);
  d["labels"] = t.labels;
  d["data"] = toNumpy(t.data);
  d["header"] = t.header;
  return d;
}

}  // namespace

PYBIND11_MODULE(_gaitapp, mod) {
  mod.doc() = "gaitapp: OpenSim models, muscle geometry, inverse dynamics and static optimization";
  py::register_exception<InputError>(mod, "InputError", PyExc_ValueError);
  py::register_exception<NumericalError>(mod, "NumericalError", PyExc_ArithmeticError);
  mod.attr("__version__") = version();
  mod.attr("git_revision") = gitRevision();

  py::class_<PyModel>(mod, "Model", "An OpenSim 4 model (.osim), compiled once and immutable.")
      .def(py::init([](const std::string& path) { return PyModel{std::shared_ptr<const Model>(loadModel(path, registry()))}; }),
           py::arg("path"))
      .def_property_readonly("name", [](const PyModel& m) { return m.model->name(); })
      .def_property_readonly("coordinates", [](const PyModel& m) {
        std::vector<std::string> n;
        for (const auto& c : m.model->coordinates()) n.push_back(c.name);
        return n;
      }, "coordinate names, CoordinateSet order (the columns of every pose array)")
      .def_property_readonly("muscles", [](const PyModel& m) {
        std::vector<std::string> n;
        for (const auto& c : m.model->muscles()) n.push_back(c.name);
        return n;
      })
      .def_property_readonly("bodies", [](const PyModel& m) {
        std::vector<std::string> n;
        for (const auto& b : m.model->bodies()) n.push_back(b.name);
        return n;
      })
      .def_property_readonly("markers", [](const PyModel& m) {
        std::vector<std::string> n;
        for (const auto& k : m.model->spec().markers) n.push_back(k.name);
        return n;
      })
      .def_property_readonly("mass", [](const PyModel& m) { return m.model->totalMass(); })
      .def_property_readonly("default_coordinates", [](const PyModel& m) { return toNumpy(m.model->defaultCoordinates()); })
      .def("_geometry", &geometry, py::arg("poses"))
      .def("_inverse_dynamics", &inverseDynamicsPy)
      .def("_static_optimization", &staticOptimizationPy);
  mod.def("read_storage", &readStoragePy, py::arg("path"), "An OpenSim .sto/.mot as a dict (time, labels, data, header).");
}
