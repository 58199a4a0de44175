#include "engine/canonical_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bath {
namespace {

// A profile row never narrower than this fraction of the box: a row where the region is thinner than
// two windows still maps one-to-one (its points then lie partly off the region and fail honestly).
constexpr double kMinRowWidth = 0.05;

}  // namespace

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
  map.lo_.fill(0.0);
  map.hi_.fill(1.0);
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

CanonicalMap CanonicalMap::fromParams(const Params& p) {
  CanonicalMap map;
  Eigen::Matrix2d j;
  j << p[2], p[4], p[3], p[5];
  map.setAffine({p[0], p[1]}, j);
  bool box = true;
  for (int k = 0; k < kProfileSamples; ++k) {
    const double lo = p[6 + k], hi = p[6 + kProfileSamples + k];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi - lo > 1e-6)) map.status_ = CanonicalMapStatus::Degenerate;
    map.lo_[static_cast<std::size_t>(k)] = lo;
    map.hi_[static_cast<std::size_t>(k)] = hi;
    box = box && lo == 0.0 && hi == 1.0;
  }
  map.shape_ = box ? MapShape::Box : MapShape::Rows;
  return map;
}

CanonicalMap::Params CanonicalMap::params() const {
  Params p;
  p[0] = origin_px_.x();
  p[1] = origin_px_.y();
  p[2] = jacobian_(0, 0);
  p[3] = jacobian_(1, 0);
  p[4] = jacobian_(0, 1);
  p[5] = jacobian_(1, 1);
  for (int k = 0; k < kProfileSamples; ++k) {
    p[6 + k] = lo_[static_cast<std::size_t>(k)];
    p[6 + kProfileSamples + k] = hi_[static_cast<std::size_t>(k)];
  }
  return p;
}

void CanonicalMap::inset(double fraction) {
  if (!valid() || !(fraction > 0.0 && fraction < 0.5)) return;
  setAffine(origin_px_ + jacobian_ * Eigen::Vector2d::Constant(fraction), jacobian_ * (1.0 - 2.0 * fraction));
}

void CanonicalMap::rowAt(double y, double* lo, double* hi, double* dlo, double* dhi) const {
  constexpr int last = kProfileSamples - 1;
  const double t = std::clamp(std::isfinite(y) ? y : 0.0, 0.0, 1.0) * last;
  const int i = std::min(static_cast<int>(t), last - 1);
  const double f = t - i;
  const auto a = static_cast<std::size_t>(i), b = a + 1;
  *lo = lo_[a] + f * (lo_[b] - lo_[a]);
  *hi = hi_[a] + f * (hi_[b] - hi_[a]);
  // Beyond the square the end rows extend unchanged.
  const bool inside = y >= 0.0 && y <= 1.0;
  *dlo = inside ? (lo_[b] - lo_[a]) * last : 0.0;
  *dhi = inside ? (hi_[b] - hi_[a]) * last : 0.0;
}

Eigen::Vector2d CanonicalMap::toImage(const Eigen::Vector2d& q) const {
  double lo, hi, dlo, dhi;
  rowAt(q.y(), &lo, &hi, &dlo, &dhi);
  return origin_px_ + jacobian_ * Eigen::Vector2d(lo + q.x() * (hi - lo), q.y());
}

Eigen::Vector2d CanonicalMap::toCanonical(const Eigen::Vector2d& image_px) const {
  const Eigen::Vector2d c = inverse_ * (image_px - origin_px_);
  double lo, hi, dlo, dhi;
  rowAt(c.y(), &lo, &hi, &dlo, &dhi);
  return {(c.x() - lo) / (hi - lo), c.y()};
}

Eigen::Vector2d CanonicalMap::directionToImage(const Eigen::Vector2d& at, const Eigen::Vector2d& d) const {
  double lo, hi, dlo, dhi;
  rowAt(at.y(), &lo, &hi, &dlo, &dhi);
  const double dx = (hi - lo) * d.x() + (dlo + at.x() * (dhi - dlo)) * d.y();
  return jacobian_ * Eigen::Vector2d(dx, d.y());
}

double CanonicalMap::meanRowWidth() const {
  double sum = 0.0;
  for (int k = 0; k < kProfileSamples; ++k) sum += hi_[static_cast<std::size_t>(k)] - lo_[static_cast<std::size_t>(k)];
  return sum / kProfileSamples;
}

void CanonicalMap::fit(const Segmentation& seg, MapRotation rotation, MapShape shape, double margin_px) {
  angle_rad_ = 0.0;
  shape_ = MapShape::Box;
  lo_.fill(0.0);
  hi_.fill(1.0);
  if (!seg.valid() || seg.bbox.empty()) {
    status_ = CanonicalMapStatus::Degenerate;
    return;
  }
  if (rotation == MapRotation::None) {
    *this = fromBox(seg.bbox);
  } else {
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
  if (shape == MapShape::Rows && valid()) fitRows(seg, std::max(0.0, margin_px));
}

void CanonicalMap::fitRows(const Segmentation& seg, double margin_px) {
  // The box's top and bottom a window's radius inside the region's.
  const double height_px = jacobian_.col(1).norm();
  if (height_px > 2.0 * margin_px + 2.0) {
    const Eigen::Vector2d down = jacobian_.col(1) / height_px;
    Eigen::Matrix2d j = jacobian_;
    j.col(1) = down * (height_px - 2.0 * margin_px);
    setAffine(origin_px_ + margin_px * down, j);
    if (!valid()) return;
  }
  const double width_px = jacobian_.col(0).norm();
  const int steps = std::max(2, static_cast<int>(std::ceil(width_px)) + 1);
  // A window at a profile row reaches a radius above and below it: the row's extent is the narrowest
  // of the lines there.
  const double band = margin_px / std::max(1.0, jacobian_.col(1).norm());
  const double inset = margin_px / width_px;
  std::array<double, kProfileSamples> lo{}, hi{};
  std::array<bool, kProfileSamples> found{};
  constexpr int last = kProfileSamples - 1;
  for (int k = 0; k <= last; ++k) {
    const double y = static_cast<double>(k) / last;
    double first_t = -1.0, last_t = 2.0;
    bool any = false;
    for (const double yy : {y - band, y, y + band}) {
      const Eigen::Vector2d a = origin_px_ + jacobian_.col(1) * yy;
      const Eigen::Vector2d step = jacobian_.col(0) / (steps - 1);
      int first = -1, end_i = -1;
      for (int i = 0; i < steps; ++i) {
        const Eigen::Vector2d p = a + step * i;
        const long u = std::lround(p.x()), v = std::lround(p.y());
        if (u < 0 || v < 0 || u >= seg.width || v >= seg.height) continue;
        if (seg.mask[static_cast<std::size_t>(v) * seg.width + static_cast<std::size_t>(u)] == 0) continue;
        if (first < 0) first = i;
        end_i = i;
      }
      if (first < 0) continue;  // a line beside the region's top or bottom: the others judge
      any = true;
      first_t = std::max(first_t, static_cast<double>(first) / (steps - 1));
      last_t = std::min(last_t, static_cast<double>(end_i) / (steps - 1));
    }
    const auto s = static_cast<std::size_t>(k);
    found[s] = any;
    lo[s] = first_t + inset;
    hi[s] = last_t - inset;
  }
  // Rows the region does not reach take their nearest neighbour's extent.
  int nearest = -1;
  for (int k = 0; k <= last && nearest < 0; ++k)
    if (found[static_cast<std::size_t>(k)]) nearest = k;
  if (nearest < 0) {
    status_ = CanonicalMapStatus::Degenerate;
    return;
  }
  for (int k = 0; k <= last; ++k) {
    const auto s = static_cast<std::size_t>(k);
    if (found[s]) {
      nearest = k;
      continue;
    }
    int next = k + 1;
    while (next <= last && !found[static_cast<std::size_t>(next)]) ++next;
    const int from = (next <= last && (nearest < 0 || next - k < k - nearest)) ? next : nearest;
    lo[s] = lo[static_cast<std::size_t>(from)];
    hi[s] = hi[static_cast<std::size_t>(from)];
  }
  // A median of three rows: one row caught on a hand or a gap does not bend the path.
  const auto median3 = [](double a, double b, double c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); };
  for (int k = 0; k <= last; ++k) {
    const auto s = static_cast<std::size_t>(k);
    const auto p = static_cast<std::size_t>(std::max(0, k - 1)), n = static_cast<std::size_t>(std::min(last, k + 1));
    double l = median3(lo[p], lo[s], lo[n]), h = median3(hi[p], hi[s], hi[n]);
    l = std::clamp(l, 0.0, 1.0);
    h = std::clamp(h, 0.0, 1.0);
    if (h - l < kMinRowWidth) {
      const double centre = std::clamp(0.5 * (l + h), 0.5 * kMinRowWidth, 1.0 - 0.5 * kMinRowWidth);
      l = centre - 0.5 * kMinRowWidth;
      h = centre + 0.5 * kMinRowWidth;
    }
    lo_[s] = l;
    hi_[s] = h;
  }
  shape_ = MapShape::Rows;
}

}  // namespace bath
