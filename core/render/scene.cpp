#include "core/render/scene.h"

#include "core/common/simtk_eigen.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/common/error.h"
#include "core/muscle/muscle_paths.h"
#include "core/render/colormap.h"
#include "core/render/vtp_reader.h"

namespace gaitapp {

namespace {
constexpr double kPi = 3.14159265358979323846;


// Body-fixed X-Y-Z rotation, as OpenSim's frame orientation.
Eigen::Matrix3d bodyFixedXYZ(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

const BodySpec* findBodySpec(const ModelSpec& spec, const std::string& name) {
  for (const auto& b : spec.bodies)
    if (b.name == name) return &b;
  return nullptr;
}
const JointSpec* findJointSpec(const ModelSpec& spec, const std::string& name) {
  for (const auto& j : spec.joints)
    if (j.name == name) return &j;
  return nullptr;
}

// Ellipsoid on the body axes whose axis ratios are those of a uniform solid ellipsoid with
// the body's diagonal moments (I_x = m (b^2 + c^2) / 5, ...), scaled to the volume
// mass / density. Products of inertia are ignored (the carved trunk's Ixy would tilt it).
// Empty if the moments violate the triangle inequality.
std::optional<Ellipsoid> equivalentEllipsoid(const BodySpec& b, double density) {
  if (b.mass <= 0) return std::nullopt;
  const Eigen::Vector3d P(b.inertia[0], b.inertia[1], b.inertia[2]);
  Eigen::Vector3d r2;
  for (int i = 0; i < 3; ++i) r2[i] = 2.5 / b.mass * (P[(i + 1) % 3] + P[(i + 2) % 3] - P[i]);
  if (r2.minCoeff() <= 0) return std::nullopt;
  Eigen::Vector3d r = r2.cwiseSqrt();
  const double volume = 4.0 / 3.0 * kPi * r.prod();
  r *= std::cbrt(b.mass / density / volume);
  Ellipsoid e;
  e.radii = r;
  return e;
}

// Mesh cache: files are read once per process and shared between scenes.
std::shared_ptr<const TriangleMesh> cachedMesh(const std::string& path) {
  static std::map<std::string, std::shared_ptr<const TriangleMesh>> cache;
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  auto mesh = std::make_shared<const TriangleMesh>(readVtp(path));
  cache.emplace(path, mesh);
  return mesh;
}

// Bones as meshes from options.geometryDir. Returns false if no body names a mesh.
bool addMeshes(const Model& model, const ModelData& data, const SceneOptions& options, Scene& out) {
  namespace fs = std::filesystem;
  bool any = false;
  for (int i = 1; i < model.nbody(); ++i) {
    const BodyInfo& bi = model.bodies()[i];
    const BodySpec* bs = findBodySpec(model.spec(), bi.name);
    if (!bs) continue;
    const SimTK::Transform& X = model.matter().getMobilizedBody(bi.mobod).getBodyTransform(data.state);
    for (const GeometrySpec& g : bs->geometry) {
      if (g.type != "Mesh" || g.meshFile.empty()) continue;
      const fs::path file = fs::path(options.geometryDir) / g.meshFile;
      if (!fs::exists(file))
        throw InputError(SourceLoc{model.spec().file, bs->loc.line, "Mesh"},
                         "mesh file '" + g.meshFile + "' not found in geometry folder " + options.geometryDir);
      MeshInstance m;
      m.mesh = cachedMesh(file.string());
      const Eigen::Matrix3d R_GB = toEigen(X.R());
      m.R = R_GB * bodyFixedXYZ(g.frame.orientation);
      m.p = toEigen(X.p()) + R_GB * g.frame.translation;
      m.scale = g.scale;
      m.color = options.boneColor;
      out.meshes.push_back(std::move(m));
      any = true;
    }
  }
  return any;
}

// Bones as analytic shapes: bodies with two or more children (pelvis, trunk) get an
// ellipsoid, a spine and girdles; the others a capsule from the origin to each child's joint
// origin, and leaves a capsule from the origin through the COM to twice its distance.
void addAnalyticBones(const Model& model, const ModelData& data, const SceneOptions& options, Scene& out) {
  const auto& bodies = model.bodies();
  std::vector<std::vector<int>> children(bodies.size());
  for (int i = 1; i < model.nbody(); ++i)
    if (bodies[i].parent >= 0) children[bodies[i].parent].push_back(i);
  auto transform = [&](int i) -> const SimTK::Transform& {
    return model.matter().getMobilizedBody(bodies[i].mobod).getBodyTransform(data.state);
  };
  for (int i = 1; i < model.nbody(); ++i) {
    const BodyInfo& bi = bodies[i];
    const BodySpec* bs = findBodySpec(model.spec(), bi.name);
    const SimTK::Transform& X = transform(i);
    const Eigen::Vector3d p = toEigen(X.p());
    const Eigen::Matrix3d R = toEigen(X.R());
    // Distal ends in ground.
    std::vector<Eigen::Vector3d> ends;
    for (int c : children[i]) {
      Eigen::Vector3d childOrigin = toEigen(transform(c).p());
      const JointSpec* js = findJointSpec(model.spec(), bodies[c].joint);
      if (js) childOrigin -= toEigen(transform(c).R()) * js->child.translation;
      ends.push_back(childOrigin);
    }
    if (ends.empty() && bi.massCenter.norm() > 0.01) ends.push_back(p + 2.0 * R * bi.massCenter);
    Capsule bone;
    bone.color = options.boneColor;
    // Trunk-like bodies: the equivalent ellipsoid at the COM (translucent: muscles inside),
    // a spine to the children's centroid and a girdle between side-by-side children.
    if (ends.size() >= 2 && bs) {
      if (auto e = equivalentEllipsoid(*bs, options.tissueDensity)) {
        e->center = p + R * bi.massCenter;
        e->R = R;
        e->color = options.trunkColor;
        out.ellipsoids.push_back(*e);
      }
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const auto& e : ends) centroid += e / static_cast<double>(ends.size());
      bone.radius = 0.02;
      bone.a = p;
      bone.b = centroid;
      out.capsules.push_back(bone);
      for (size_t k = 0; k < ends.size(); ++k)
        for (size_t l = k + 1; l < ends.size(); ++l) {
          const Eigen::Vector3d d = R.transpose() * (ends[l] - ends[k]);  // in the body frame
          if (std::abs(d.z()) < 2 * std::hypot(d.x(), d.y())) continue;
          bone.a = ends[k];
          bone.b = ends[l];
          out.capsules.push_back(bone);
        }
      // Decoration: a head above a trunk whose children sit high (the shoulders).
      const Eigen::Vector3d up = R.transpose() * (centroid - p);
      if (options.head && up.y() > 0.2) {
        Ellipsoid head;
        head.center = centroid + R * Eigen::Vector3d(0, 0.2, 0);
        head.radii = Eigen::Vector3d(0.1, 0.115, 0.09);
        head.R = R;
        head.color = options.trunkColor;
        head.color.a = 1;
        out.ellipsoids.push_back(head);
      }
      continue;
    }
    // Limb segments: a bone of radius from the segment's mass, length and density (a third
    // of the flesh radius, so that the muscles on its surface stay visible).
    double totalLength = 0;
    for (const auto& e : ends) totalLength += (e - p).norm();
    for (const auto& e : ends) {
      if ((e - p).norm() < 1e-3) continue;
      const double flesh = std::sqrt(bi.mass / (options.tissueDensity * kPi * totalLength));
      bone.a = p;
      bone.b = e;
      bone.radius = std::clamp(flesh / 3.0, 0.008, 0.03);
      out.capsules.push_back(bone);
    }
    if (ends.empty()) {
      Ellipsoid s;
      s.center = p;
      s.radii.setConstant(0.015);
      s.color = options.boneColor;
      out.ellipsoids.push_back(s);
    }
  }
}

// Muscles: polylines through the active path points, coloured by activation.
void addMuscles(const Model& model, const ModelData& data, const Eigen::VectorXd& activation,
                const SceneOptions& options, Scene& out) {
  Eigen::Matrix<double, 3, Eigen::Dynamic> points;
  for (int m = 0; m < model.nmuscle(); ++m) {
    const int n = activePathPoints(model, data, m, points);
    if (n < 2) continue;
    LineStrip s;
    s.points.reserve(n);
    for (int k = 0; k < n; ++k) s.points.push_back(points.col(k));
    s.radius = options.muscleRadius;
    s.color = viridis(activation.size() ? activation[m] : 0.0);
    out.lines.push_back(std::move(s));
  }
}

// Floor, footprints, ground forces, COG with its projection, ZMP.
void addOverlay(const Model& model, const ModelData& data, const SceneOverlay& overlay,
                const SceneOptions& options, Scene& out) {
  const double y0 = options.floorY;
  Quad floor;
  floor.center = Eigen::Vector3d(options.floorCenterX, y0, options.floorCenterZ);
  floor.halfU = Eigen::Vector3d(options.floorHalfSize, 0, 0);
  floor.halfV = Eigen::Vector3d(0, 0, options.floorHalfSize);
  floor.color = Rgba{0.86f, 0.87f, 0.89f, 1};
  floor.gridSpacing = options.gridSpacing;
  floor.gridColor = Rgba{0.55f, 0.57f, 0.62f, 1};
  out.quads.push_back(floor);
  for (const Footprint& f : overlay.footprints) {
    Quad q;
    const Eigen::Vector3d along(std::cos(f.heading), 0, -std::sin(f.heading));
    const Eigen::Vector3d across(std::sin(f.heading), 0, std::cos(f.heading));
    q.center = Eigen::Vector3d(f.center.x(), y0 + 0.002, f.center.z());
    q.halfU = 0.5 * f.length * along;
    q.halfV = 0.5 * f.width * across;
    q.color = f.right ? Rgba{0.85f, 0.33f, 0.20f, 0.45f} : Rgba{0.20f, 0.42f, 0.80f, 0.45f};
    out.quads.push_back(q);
  }
  for (const GroundForce& g : overlay.forces) {
    if (g.force.norm() < 1e-6) continue;
    Arrow a;
    a.tail = g.cop;
    a.tip = g.cop + options.forceScale * g.force;
    a.radius = 0.008;
    a.color = Rgba{0.10f, 0.62f, 0.30f, 1};
    out.arrows.push_back(a);
  }
  if (options.centerOfMass) {
    const Eigen::Vector3d c = centerOfMass(model, data);
    Ellipsoid s;
    s.center = c;
    s.radii.setConstant(0.035);
    s.color = Rgba{0.95f, 0.75f, 0.10f, 1};
    out.ellipsoids.push_back(s);
    Capsule plumb;
    plumb.a = c;
    plumb.b = Eigen::Vector3d(c.x(), y0, c.z());
    plumb.radius = 0.003;
    plumb.color = Rgba{0.95f, 0.75f, 0.10f, 1};
    out.capsules.push_back(plumb);
    Ellipsoid proj = s;
    proj.center = plumb.b;
    proj.radii = Eigen::Vector3d(0.03, 0.004, 0.03);
    out.ellipsoids.push_back(proj);
  }
  if (overlay.zmp) {
    Ellipsoid z;
    z.center = Eigen::Vector3d(overlay.zmp->x(), y0, overlay.zmp->z());
    z.radii = Eigen::Vector3d(0.03, 0.006, 0.03);
    z.color = Rgba{0.80f, 0.10f, 0.55f, 1};
    out.ellipsoids.push_back(z);
  }
}
}  // namespace

void Scene::clear() {
  capsules.clear();
  ellipsoids.clear();
  lines.clear();
  arrows.clear();
  quads.clear();
  meshes.clear();
}

Eigen::Vector3d centerOfMass(const Model& model, const ModelData& data) {
  return toEigen(model.matter().calcSystemMassCenterLocationInGround(data.state));
}

void buildScene(const Model& model, const ModelData& data, const Eigen::VectorXd& activation,
                const SceneOverlay& overlay, const SceneOptions& options, Scene& out) {
  if (activation.size() != 0 && activation.size() != model.nmuscle())
    throw InputError("scene activation: expected " + std::to_string(model.nmuscle()) + " values, got " +
                     std::to_string(activation.size()));
  out.clear();
  // Bones: meshes if a geometry folder is given (and the model names meshes), else shapes.
  if (options.geometryDir.empty() || !addMeshes(model, data, options, out)) addAnalyticBones(model, data, options, out);
  if (options.muscles) addMuscles(model, data, activation, options, out);
  addOverlay(model, data, overlay, options, out);
}

Camera frontalCamera(const Eigen::Vector3d& target, double distance, double fovy) {
  Camera c;
  c.target = target;
  c.eye = target + Eigen::Vector3d(distance, 0, 0);
  c.fovy = fovy;
  return c;
}

Camera sagittalCamera(const Eigen::Vector3d& target, double distance, double fovy) {
  Camera c;
  c.target = target;
  c.eye = target + Eigen::Vector3d(0, 0, distance);
  c.fovy = fovy;
  return c;
}

Eigen::Matrix4d viewMatrix(const Camera& camera) {
  const Eigen::Vector3d f = (camera.target - camera.eye).normalized();
  const Eigen::Vector3d s = f.cross(camera.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(camera.eye);
  V(1, 3) = -u.dot(camera.eye);
  V(2, 3) = f.dot(camera.eye);
  return V;
}

Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect) {
  const double t = 1.0 / std::tan(0.5 * camera.fovy * kPi / 180.0);
  const double n = camera.znear, f = camera.zfar;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = (f + n) / (n - f);
  P(2, 3) = 2 * f * n / (n - f);
  P(3, 2) = -1;
  return P;
}

std::optional<Eigen::Vector3d> projectToPixel(const Camera& camera, const Viewport& viewport,
                                             const Eigen::Vector3d& p) {
  const double aspect = static_cast<double>(viewport.width) / viewport.height;
  const Eigen::Vector4d clip = projectionMatrix(camera, aspect) * viewMatrix(camera) * p.homogeneous();
  if (clip.w() <= 0) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return Eigen::Vector3d(viewport.x + 0.5 * (ndc.x() + 1) * viewport.width,
                         viewport.y + 0.5 * (1 - ndc.y()) * viewport.height, ndc.z());
}

}  // namespace gaitapp
