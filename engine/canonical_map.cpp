#include "engine/canonical_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bath {

void CanonicalMap::setAffine(const Eigen::Vector2d& origin, const Eigen::Matrix2d& jacobian) {
  origin_px_ = origin;
  jacobian_ = jacobian;
  // A box one pixel thin cannot be inverted meaningfully: the map would not be one-to-one.
  const double det = jacobian.determinant();
  if (!std::isfinite(det) || std::abs(det) < 1e-9 || jacobian.col(0).norm() < 1.0 || jacobian.col(1).norm() < 1.0) {
    status_ = CanonicalMapStatus::Degenerate;
    inverse_.setZero();
    return;
  }
  inverse_ = jacobian.inverse();
  status_ = CanonicalMapStatus::Valid;
}

CanonicalMap CanonicalMap::fromBox(const PixelBox& box) {
  CanonicalMap map;
  if (box.empty()) {
    map.status_ = CanonicalMapStatus::Degenerate;
    return map;
  }
  Eigen::Matrix2d j = Eigen::Matrix2d::Zero();
  j(0, 0) = box.u_max - box.u_min;
  j(1, 1) = box.v_max - box.v_min;
  map.setAffine({static_cast<double>(box.u_min), static_cast<double>(box.v_min)}, j);
  return map;
}

void CanonicalMap::inset(double fraction) {
  if (!valid() || !(fraction > 0.0 && fraction < 0.5)) return;
  setAffine(origin_px_ + jacobian_ * Eigen::Vector2d::Constant(fraction), jacobian_ * (1.0 - 2.0 * fraction));
}

void CanonicalMap::fit(const Segmentation& seg, MapRotation rotation) {
  angle_rad_ = 0.0;
  if (!seg.valid() || seg.bbox.empty()) {
    status_ = CanonicalMapStatus::Degenerate;
    return;
  }
  if (rotation == MapRotation::None) {
    *this = fromBox(seg.bbox);
    return;
  }
  // Principal axis of the mask from its second moments.
  const Eigen::Matrix2d& c = seg.covariance_px2;
  double angle = 0.5 * std::atan2(2.0 * c(0, 1), c(0, 0) - c(1, 1));
  // Of the two perpendicular principal axes take the one nearest the u axis, so the rotation stays
  // within ±45° and the map changes continuously as the region turns slowly.
  if (angle > std::numbers::pi / 4) angle -= std::numbers::pi / 2;
  if (angle < -std::numbers::pi / 4) angle += std::numbers::pi / 2;
  const Eigen::Vector2d ax(std::cos(angle), std::sin(angle));  // canonical x in the image (u >= 0)
  const Eigen::Vector2d ay(-ax.y(), ax.x());                    // canonical y (v >= 0)
  double a_min = std::numeric_limits<double>::infinity(), a_max = -a_min;
  double b_min = a_min, b_max = -a_min;
  const PixelBox& box = seg.bbox;
  for (int v = box.v_min; v <= box.v_max; ++v) {
    const std::uint8_t* row = seg.mask.data() + static_cast<std::size_t>(v) * seg.width;
    for (int u = box.u_min; u <= box.u_max; ++u) {
      if (row[u] == 0) continue;
      const double a = ax.x() * u + ax.y() * v;
      const double b = ay.x() * u + ay.y() * v;
      a_min = std::min(a_min, a);
      a_max = std::max(a_max, a);
      b_min = std::min(b_min, b);
      b_max = std::max(b_max, b);
    }
  }
  Eigen::Matrix2d j;
  j.col(0) = ax * (a_max - a_min);
  j.col(1) = ay * (b_max - b_min);
  setAffine(a_min * ax + b_min * ay, j);
  angle_rad_ = angle;
}

}  // namespace bath
