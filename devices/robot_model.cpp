#include "devices/robot_model.h"

#include "devices/data_dir.h"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace bath {
namespace {

constexpr std::size_t kMaxUrdfBytes = 1u << 20;
constexpr double kMaxSize_m = 5.0;  // no link of a washing arm is larger

bool finite(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool toIsometry(const urdf::Pose& p, Eigen::Isometry3d* out) {
  const urdf::Rotation& r = p.rotation;
  if (!finite(p.position) || !std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z) || !std::isfinite(r.w))
    return false;
  if (std::abs(p.position.x) > kMaxSize_m || std::abs(p.position.y) > kMaxSize_m || std::abs(p.position.z) > kMaxSize_m)
    return false;
  Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  if (!(q.norm() > 0.5)) return false;
  *out = Eigen::Isometry3d::Identity();
  out->linear() = q.normalized().toRotationMatrix();
  out->translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return true;
}

bool sizeOk(double s) { return std::isfinite(s) && s > 0.0 && s <= kMaxSize_m; }

bool readShape(const urdf::Collision& c, RobotShape* shape, std::string* why) {
  if (!c.geometry) {
    *why = "a collision without geometry";
    return false;
  }
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      shape->kind = RobotShape::Kind::Box;
      shape->size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      if (!sizeOk(b.dim.x) || !sizeOk(b.dim.y) || !sizeOk(b.dim.z)) {
        *why = "a box whose size is not finite, positive and at most 5 m";
        return false;
      }
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      shape->kind = RobotShape::Kind::Cylinder;
      shape->size = Eigen::Vector3d(y.radius, y.length, 0.0);
      if (!sizeOk(y.radius) || !sizeOk(y.length)) {
        *why = "a cylinder whose radius or length is not finite, positive and at most 5 m";
        return false;
      }
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*c.geometry);
      shape->kind = RobotShape::Kind::Sphere;
      shape->size = Eigen::Vector3d(s.radius, 0.0, 0.0);
      if (!sizeOk(s.radius)) {
        *why = "a sphere whose radius is not finite, positive and at most 5 m";
        return false;
      }
      break;
    }
    default:
      *why = "a mesh collision shape (only box, cylinder and sphere are read)";
      return false;
  }
  if (!toIsometry(c.origin, &shape->origin)) {
    *why = "a collision origin that is not finite or lies over 5 m away";
    return false;
  }
  return true;
}

}  // namespace

std::shared_ptr<const RobotModel> RobotModel::parse(const std::string& text, const std::string& source,
                                                    std::string* error) {
  auto fail = [&](const std::string& why) -> std::shared_ptr<const RobotModel> {
    if (error) *error = "robot model " + source + ": " + why;
    return nullptr;
  };
  if (text.size() > kMaxUrdfBytes) return fail("larger than 1 MiB");
  // urdfdom reports its parse errors through console_bridge on stderr; the one-line error here is
  // the only message a user should see.
  console_bridge::noOutputHandler();
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    return fail(std::string("not valid URDF (") + e.what() + ")");
  }
  if (!urdf) return fail("not valid URDF (urdfdom could not parse it)");
  urdf::LinkConstSharedPtr link = urdf->getRoot();
  if (!link) return fail("no root link");
  std::shared_ptr<RobotModel> model(new RobotModel);
  model->name_ = urdf->getName();
  int count = 0;
  std::size_t shapes = 0;
  while (link) {
    if (count >= kRobotLinkCount) return fail("more than five links in the chain (base, upper arm, forearm, wrist, tool)");
    RobotLink& out = model->links_[static_cast<std::size_t>(count)];
    out.name = link->name;
    for (const auto& c : link->collision_array) {
      if (!c) continue;
      RobotShape shape;
      std::string why;
      if (!readShape(*c, &shape, &why)) return fail("link " + link->name + " has " + why);
      out.shapes.push_back(shape);
    }
    // urdfdom leaves a lone <collision> in `collision` only in some versions.
    if (link->collision_array.empty() && link->collision) {
      RobotShape shape;
      std::string why;
      if (!readShape(*link->collision, &shape, &why)) return fail("link " + link->name + " has " + why);
      out.shapes.push_back(shape);
    }
    shapes += out.shapes.size();
    if (link->child_joints.size() > 1) return fail("link " + link->name + " branches; the arm must be one chain");
    if (link->child_joints.empty()) {
      link.reset();
    } else {
      const urdf::JointSharedPtr& joint = link->child_joints.front();
      if (!joint) return fail("link " + link->name + " has an empty joint");
      if (count < kRobotLinkCount - 1 &&
          !toIsometry(joint->parent_to_joint_origin_transform, &model->joints_[static_cast<std::size_t>(count)]))
        return fail("joint " + joint->name + " has an origin that is not finite or lies over 5 m away");
      link = link->child_links.empty() ? nullptr : urdf::LinkConstSharedPtr(link->child_links.front());
    }
    ++count;
  }
  if (count != kRobotLinkCount)
    return fail("a chain of " + std::to_string(count) +
                " links; five are needed (base, upper arm, forearm, wrist, tool)");
  if (shapes == 0) return fail("no collision shapes");
  if (!(model->upperArmLength_m() > 0.01) || !(model->forearmLength_m() > 0.01))
    return fail("the elbow or wrist joint is less than 1 cm from the joint before it");
  return model;
}

std::shared_ptr<const RobotModel> RobotModel::load(const std::string& path, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "robot model " + path + ": cannot be read";
    return nullptr;
  }
  std::string text;
  text.resize(kMaxUrdfBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) {
    if (error) *error = "robot model " + path + ": cannot be read";
    return nullptr;
  }
  return parse(text, path, error);
}

std::string RobotModel::defaultPath() { return (dataDir() / "robot" / "bathassist_arm.urdf").string(); }

RobotPosture solvePosture(const RobotModel& model, const RobotMount& mount, const Pose& tool_in_camera) {
  RobotPosture out;
  const auto& j = model.joints();
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() = tool_in_camera.rotation();
  tool.translation() = tool_in_camera.position;
  const Eigen::Isometry3d wrist = tool * j[kToolLink - 1].inverse();
  const Eigen::Isometry3d& base = mount.base_in_camera;
  const Eigen::Vector3d shoulder = (base * j[kUpperArmLink - 1]).translation();
  const double l1 = model.upperArmLength_m(), l2 = model.forearmLength_m();
  Eigen::Vector3d to_wrist = wrist.translation() - shoulder;
  double d = to_wrist.norm();
  const Eigen::Vector3d u = d > 1e-9 ? Eigen::Vector3d(to_wrist / d) : Eigen::Vector3d::UnitZ();
  // The elbow's side: the hint made perpendicular to the shoulder-wrist line.
  Eigen::Vector3d side = mount.elbow_hint - mount.elbow_hint.dot(u) * u;
  if (side.norm() < 1e-9) side = u.unitOrthogonal();
  side.normalize();
  Eigen::Vector3d elbow;
  if (d >= l1 + l2 || d <= std::abs(l1 - l2)) {
    out.reachable = false;
    elbow = d >= l1 + l2 ? Eigen::Vector3d(shoulder + l1 * u) : Eigen::Vector3d(shoulder + l1 * side);
  } else {
    // Law of cosines: the elbow's distance along the shoulder-wrist line and off it.
    const double a = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
    const double h = std::sqrt(std::max(0.0, l1 * l1 - a * a));
    elbow = shoulder + a * u + h * side;
  }
  // A link frame with its z axis from `from` to `to` and its x axis towards the elbow's side.
  auto along = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    Eigen::Vector3d z = to - from;
    z = z.norm() > 1e-9 ? Eigen::Vector3d(z.normalized()) : u;
    Eigen::Vector3d x = side - side.dot(z) * z;
    if (x.norm() < 1e-9) x = z.unitOrthogonal();
    x.normalize();
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear().col(0) = x;
    t.linear().col(1) = z.cross(x);
    t.linear().col(2) = z;
    t.translation() = from;
    return t;
  };
  out.link_in_camera[kBaseLink] = base;
  out.link_in_camera[kUpperArmLink] = along(shoulder, elbow);
  out.link_in_camera[kForearmLink] =
      along(elbow, out.reachable ? wrist.translation() : Eigen::Vector3d(elbow + l2 * (wrist.translation() - elbow).normalized()));
  out.link_in_camera[kWristLink] = wrist;
  out.link_in_camera[kToolLink] = tool;
  return out;
}

}  // namespace bath
