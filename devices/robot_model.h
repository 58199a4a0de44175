// The washing arm's body as the camera sees it: its links' collision shapes (boxes, cylinders,
// spheres) read from a URDF file with urdfdom, and their poses solved from the tool pose the arm
// executes by a small analytic shoulder-elbow-wrist IK from a fixed base beside the person.
// The simulated camera draws these links into its frames (devices/robot_renderer.h) and the
// self-filter masks the pixels they explain (devices/robot_self_filter.h).
#pragma once

#include "engine/pose.h"

#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace bath {

struct RobotShape {
  enum class Kind { Box, Cylinder, Sphere };
  Kind kind = Kind::Sphere;
  // Box: full edge lengths x, y, z. Cylinder: radius, length (along the shape's z), 0. Sphere: radius, 0, 0.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in its link's frame
};

struct RobotLink {
  std::string name;
  std::vector<RobotShape> shapes;
};

// The chain the IK solves, in order: base, upper arm, forearm, wrist, tool.
enum RobotLinkRole : int { kBaseLink = 0, kUpperArmLink, kForearmLink, kWristLink, kToolLink, kRobotLinkCount };

class RobotModel {
 public:
  // Parses URDF text; `source` names it in messages (a file path). Null and a one-line *error when
  // the text is not URDF, a shape is not a box/cylinder/sphere or has a size that is not finite and
  // positive, or the links are not one chain of five (base -> upper arm -> forearm -> wrist -> tool).
  static std::shared_ptr<const RobotModel> parse(const std::string& urdf_text, const std::string& source,
                                                 std::string* error);
  // Reads and parses a file (at most 1 MiB).
  static std::shared_ptr<const RobotModel> load(const std::string& path, std::string* error);
  // The arm shipped with the program: robot/bathassist_arm.urdf in dataDir() (devices/data_dir.h).
  static std::string defaultPath();

  const std::string& name() const { return name_; }
  const std::array<RobotLink, kRobotLinkCount>& links() const { return links_; }
  // Joint origins as the URDF gives them: joint i places link i+1 in link i's frame.
  const std::array<Eigen::Isometry3d, kRobotLinkCount - 1>& joints() const { return joints_; }
  double upperArmLength_m() const { return joints_[kForearmLink - 1].translation().norm(); }
  double forearmLength_m() const { return joints_[kWristLink - 1].translation().norm(); }

 private:
  RobotModel() = default;
  std::string name_;
  std::array<RobotLink, kRobotLinkCount> links_;
  std::array<Eigen::Isometry3d, kRobotLinkCount - 1> joints_;
};

// Where the arm's base stands and which way its elbow bends, in the camera frame.
struct RobotMount {
  // Beside the seated person (to the right of the back in the image, above shoulder height), level
  // with the skin: the arm reaches in from the upper side, so it hides ground already washed on a
  // top-to-bottom path rather than the path ahead.
  Eigen::Isometry3d base_in_camera = defaultBase();
  // The elbow is lifted towards this direction (camera frame), up and out to the side.
  Eigen::Vector3d elbow_hint = Eigen::Vector3d(0.5, -1.0, -0.3);
  // Where the tool waits before a routine (camera frame): beside the person below the base, the arm
  // folded out of the camera's view of the back, so the camera sees the start of the path.
  Eigen::Vector3d parked_tool = Eigen::Vector3d(0.40, -0.10, 0.80);

  static Eigen::Isometry3d defaultBase() {
    // The base's z axis (its shoulder joint's offset) points at the camera: x stays, y and z turn over.
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    t.translation() = Eigen::Vector3d(0.40, -0.30, 1.10);
    return t;
  }
};

// Every link's frame in the camera frame for one tool pose.
struct RobotPosture {
  std::array<Eigen::Isometry3d, kRobotLinkCount> link_in_camera;
  // false: the wrist is out of the arm's reach; the arm is drawn stretched towards it.
  bool reachable = true;
};

// Solves the shoulder-elbow-wrist IK for a tool pose in the camera frame: the wrist sits where the
// tool's mount joint puts it, the shoulder where the base's joint puts it, and the elbow on the
// circle the upper arm and forearm lengths allow, on the side of `mount.elbow_hint`.
RobotPosture solvePosture(const RobotModel& model, const RobotMount& mount, const Pose& tool_in_camera);

}  // namespace bath
