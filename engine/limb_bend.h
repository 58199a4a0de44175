// A limb's centre line as two straight pieces meeting at a bend (an elbow, a knee, an ankle): the
// limb presets' (engine/segmentation_limbs.cpp) way of finding where a limb bends.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace bath {

struct Bend {
  bool found = false;
  double at_px = 0.0;  // geodesic distance of the centre-line point nearest the two lines' meeting
  double deg = 0.0;    // angle between the pieces
  Eigen::Vector3d meet = Eigen::Vector3d::Zero();  // where the two lines pass nearest each other
  Eigen::Vector3d in = Eigen::Vector3d::UnitX(), out = Eigen::Vector3d::UnitX();  // both pointing away from the trunk
};

// The centre line's first m points (`line`, each standing for count[i] pixels, at_px[i] geodesic
// pixels from the trunk): points 0..k on one line, k..m-1 on another, each line the principal axis of
// its points weighted by the counts; the break k with the least sum of squared distances to the
// lines wins. Looked for between 15 % and 85 % of the length; the points within `thickness_px` of the
// trunk (where the geodesic front still runs along the trunk's outline) and within half of it of the
// break (where the front turns round the bend's inside) are left out of the fits. Not found with
// fewer than 7 points.
Bend fitTwoLines(const std::vector<Eigen::Vector3d>& line, const std::vector<int>& count,
                 const std::vector<double>& at_px, std::size_t m, double thickness_px);

}  // namespace bath
