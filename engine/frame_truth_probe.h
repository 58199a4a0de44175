// The ground truth a simulated frame knows under a tool pose: the pixel where the tool axis meets
// the surface (tool position + stand-off along the tool's z axis, projected into the image), and
// the true normal and noise-free surface point there. Shared by the session recorder and the live
// plots, so both judge a pose the same way `eval` does (engine/table_one.h).
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"

#include <Eigen/Geometry>

#include <optional>

namespace bath {

struct SurfaceTruth {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, towards the camera, base frame
  std::optional<Eigen::Vector3d> point;              // base frame; none without noise-free depth
};

// Nullopt when the frame has no truth, the point is behind the camera or outside the image, or
// the pixel sees nothing. `tool` is in the base frame; `camera_to_base` is the camera's pose there.
// `patch_radius_m` > 0 (needs the noise-free depth): the normal is the mean of the true normals over
// the surface within that distance of the point under the pixel (a sponge-sized patch), not the
// one pixel's. A triangle mesh's per-pixel normals are its facets': on the 6,890-vertex body of
// sim:back they jump by 10-20° from one facet to the next (at the spine from one pixel to the next),
// which no surface under a sponge does; the mean over a disc is the smooth surface's normal at its
// centre to second order. 0 = the pixel's own normal (exact on the box's flat faces).
std::optional<SurfaceTruth> truthUnderTool(const DepthFrame& frame, const Pose& tool, double standoff_m,
                                           const Eigen::Isometry3d& camera_to_base, double patch_radius_m = 0.0);

}  // namespace bath
