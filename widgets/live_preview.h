// The carer's live preview, computed on the GUI side at display rate with the engine's own surface mapper:
// the body region segmented in the newest frame and the washing path fitted on it, exactly as the engine
// will map it (independent of the engine thread, so it also runs before Start).
#pragma once

#include "engine/canonical_path.h"
#include "engine/depth_frame.h"
#include "engine/pose.h"
#include "widgets/routine_document.h"

#include <QCoreApplication>
#include <QPointF>
#include <QRect>
#include <QString>
#include <QVector>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bath {

class FitterMapper;
struct Routine;

struct PreviewResult {
  bool region_ok = false;
  QString region_text;  // what was found, or why nothing was, in plain words
  std::vector<std::uint8_t> mask;
  int width = 0;
  int height = 0;
  QRect bbox;
  QVector<QPointF> path_uv;                // fitted path in image pixels (where the sponge touches)
  QVector<bool> path_valid;                // a trustworthy pose exists there
  std::vector<Eigen::Vector3d> path_xyz;   // fitted path on the body, camera frame (m)
  std::vector<bool> path_xyz_valid;       // false: no safe pose (drawn red where it lies on the body)
  std::vector<Pose> path_poses;            // the pose at each path point, on the skin (valid as above)
  double path_length_m = 0.0;              // length of one pass on the body
  int valid_poses = 0;
};

// The region spec string (engine/segmentation.h spelling) for a routine, or empty with *why when the
// carer still has to drag a box.
std::string regionSpecFor(const RoutineDocument& routine, QString* why);

class LivePreview {
  // Its sentences are translated in the context lupdate gives its member functions.
  Q_DECLARE_TR_FUNCTIONS(bath::LivePreview)

 public:
  LivePreview();
  ~LivePreview();
  // Takes the routine's region and path; call again after every edit. `engine_routine` is the routine
  // as the engine will get it (nullopt when there is none yet: no path).
  void configure(const RoutineDocument& routine, const std::optional<Routine>& engine_routine);
  PreviewResult update(const DepthFramePtr& frame);

 private:
  std::unique_ptr<FitterMapper> mapper_;
  CanonicalPath path_;
  QString not_ready_;  // why there is no preview (no region chosen, no path)
  QString region_name_;
};

}  // namespace bath
