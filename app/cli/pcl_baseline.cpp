// The only translation unit that includes PCL: the reference implementation the benchmark compares
// against. It is meant to be the fastest way a PCL user would write the job with stock PCL calls, so
// the ratio the benchmark prints is an honest one.
#include "cli/pcl_baseline.h"

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/passthrough.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bath::cli {

std::string pclVariantName(PclVariant variant, PclFilter filter) {
  const std::string f = filter == PclFilter::CropBox ? "PCL CropBox" : "PCL PassThrough(z)";
  switch (variant) {
    case PclVariant::BallWindows: return f + " + ball windows, computeMeanAndCovarianceMatrix/eigen33";
    case PclVariant::IntegralImageCovariance: return f + " + IntegralImageNormalEstimation (COVARIANCE_MATRIX)";
    case PclVariant::IntegralImageAverage3DGradient: return f + " + IntegralImageNormalEstimation (AVERAGE_3D_GRADIENT)";
    case PclVariant::FixedWindow11: return f + " + 11x11 px windows, computeMeanAndCovarianceMatrix/eigen33";
  }
  return f;
}

struct PclBaseline::Impl {
  PclVariant variant;
  double radius_m;
  int points;
  CanonicalPath path;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ>::Ptr filtered{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal> normals;
  // true: keep the removed indices, which setKeepOrganized needs (PCL warns otherwise).
  pcl::CropBox<pcl::PointXYZ> crop{true};
  pcl::PassThrough<pcl::PointXYZ> pass{true};
  PclFilter filter = PclFilter::CropBox;
  int preview_row_step = 1;
  int kept = 0;
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> integral;
  pcl::Indices window;
  pcl::IndicesPtr centres{new pcl::Indices};
  std::vector<Eigen::Vector3d> result;
  // Ray slopes per column and row, so the conversion is two multiplications per pixel.
  std::vector<float> ray_u, ray_v;
  int ray_width = 0, ray_height = 0;
  double ray_fx = 0.0, ray_fy = 0.0, ray_cx = 0.0, ray_cy = 0.0;
};

PclBaseline::PclBaseline(PclVariant variant, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max,
                         double window_radius_m, int points, CanonicalPath path, PclFilter filter,
                         int preview_row_step)
    : impl_(std::make_unique<Impl>()) {
  impl_->variant = variant;
  impl_->filter = filter;
  impl_->preview_row_step = std::max(1, preview_row_step);
  impl_->pass.setFilterFieldName("z");
  impl_->pass.setFilterLimits(static_cast<float>(box_min.z()), static_cast<float>(box_max.z()));
  impl_->pass.setKeepOrganized(true);
  impl_->radius_m = window_radius_m;
  impl_->points = points;
  impl_->path = std::move(path);
  impl_->result.assign(static_cast<std::size_t>(points), Eigen::Vector3d::Constant(std::nan("")));
  impl_->crop.setMin(Eigen::Vector4f(static_cast<float>(box_min.x()), static_cast<float>(box_min.y()),
                                     static_cast<float>(box_min.z()), 1.0f));
  impl_->crop.setMax(Eigen::Vector4f(static_cast<float>(box_max.x()), static_cast<float>(box_max.y()),
                                     static_cast<float>(box_max.z()), 1.0f));
  impl_->crop.setKeepOrganized(true);  // the image structure is what the windows need
  impl_->window.reserve(128 * 128);
  impl_->centres->reserve(static_cast<std::size_t>(points));
}

PclBaseline::~PclBaseline() = default;

Eigen::Vector3d PclBaseline::normal(int i) const { return impl_->result[static_cast<std::size_t>(i)]; }

int PclBaseline::keptPoints() const { return impl_->kept; }

int PclBaseline::run(const DepthFrame& frame) {
  Impl& m = *impl_;
  const Intrinsics& k = frame.intrinsics;
  if (m.ray_width != k.width || m.ray_height != k.height || m.ray_fx != k.fx || m.ray_fy != k.fy ||
      m.ray_cx != k.cx || m.ray_cy != k.cy) {
    m.ray_u.resize(static_cast<std::size_t>(k.width));
    m.ray_v.resize(static_cast<std::size_t>(k.height));
    for (int u = 0; u < k.width; ++u) m.ray_u[static_cast<std::size_t>(u)] = static_cast<float>((u - k.cx) / k.fx);
    for (int v = 0; v < k.height; ++v) m.ray_v[static_cast<std::size_t>(v)] = static_cast<float>((v - k.cy) / k.fy);
    m.ray_width = k.width;
    m.ray_height = k.height;
    m.ray_fx = k.fx;
    m.ray_fy = k.fy;
    m.ray_cx = k.cx;
    m.ray_cy = k.cy;
  }
  // Organized cloud from the depth image, NaN where there is no return.
  pcl::PointCloud<pcl::PointXYZ>& cloud = *m.cloud;
  cloud.resize(static_cast<std::uint32_t>(k.width), static_cast<std::uint32_t>(k.height));
  cloud.is_dense = false;
  const float* depth = frame.depth_m.data();
  for (int v = 0; v < k.height; ++v) {
    const float rv = m.ray_v[static_cast<std::size_t>(v)];
    pcl::PointXYZ* row = &cloud[static_cast<std::size_t>(v) * k.width];
    const float* drow = depth + static_cast<std::size_t>(v) * k.width;
    for (int u = 0; u < k.width; ++u) {
      const float z = drow[u];
      row[u].x = m.ray_u[static_cast<std::size_t>(u)] * z;
      row[u].y = rv * z;
      row[u].z = z;
    }
  }
  // The paper's Cartesian filter: one pass, removed points set to NaN in place of their pixel.
  if (m.filter == PclFilter::CropBox) {
    m.crop.setInputCloud(m.cloud);
    m.crop.filter(*m.filtered);
  } else {
    m.pass.setInputCloud(m.cloud);
    m.pass.filter(*m.filtered);
  }
  const pcl::PointCloud<pcl::PointXYZ>& f = *m.filtered;

  // Bounding box of the valid pixels, and their mean depth for pixels without one.
  int u_min = k.width, u_max = -1, v_min = k.height, v_max = -1;
  double depth_sum = 0.0;
  int count = 0;
  for (int v = 0; v < k.height; ++v) {
    const pcl::PointXYZ* row = &f[static_cast<std::size_t>(v) * k.width];
    for (int u = 0; u < k.width; ++u)
      if (std::isfinite(row[u].z)) {
        u_min = std::min(u_min, u);
        u_max = std::max(u_max, u);
        v_min = std::min(v_min, v);
        v_max = v;
        depth_sum += row[u].z;
        ++count;
      }
  }
  m.kept = count;
  std::fill(m.result.begin(), m.result.end(), Eigen::Vector3d::Constant(std::nan("")));
  if (count == 0) return 0;
  const double mean_depth = depth_sum / count;

  auto pixelOf = [&](int i) {
    const double s = m.points > 1 ? static_cast<double>(i) / (m.points - 1) : 0.0;
    const Eigen::Vector2d q = m.path.at(s);
    return Eigen::Vector2i(static_cast<int>(std::lround(u_min + q.x() * (u_max - u_min))),
                           static_cast<int>(std::lround(v_min + q.y() * (v_max - v_min))));
  };
  int found = 0;
  if (m.variant == PclVariant::BallWindows || m.variant == PclVariant::FixedWindow11) {
    const bool ball = m.variant == PclVariant::BallWindows;
    const float r2 = static_cast<float>(m.radius_m * m.radius_m);
    const double focal = std::max(k.fx, k.fy);
    Eigen::Matrix3f cov;
    Eigen::Vector4f centroid;
    for (int i = 0; i < m.points; ++i) {
      const Eigen::Vector2i px = pixelOf(i);
      pcl::PointXYZ centre = f[static_cast<std::size_t>(px.y()) * k.width + px.x()];
      if (!std::isfinite(centre.z)) {
        // No point under the pixel: its ray at the region's mean depth.
        const float z = static_cast<float>(mean_depth);
        centre = {m.ray_u[static_cast<std::size_t>(px.x())] * z, m.ray_v[static_cast<std::size_t>(px.y())] * z, z};
      }
      // The pipeline's pixel reach of the ball (same cap), or the fixed 11 x 11 window.
      const int r = ball ? std::clamp(static_cast<int>(std::ceil(m.radius_m * focal / centre.z)), 1, 40) : 5;
      m.window.clear();
      const int step = i + 1 < m.points ? m.preview_row_step : 1;
      const int v_first = px.y() - (std::min(r, px.y()) / step) * step;
      for (int v = v_first; v <= std::min(k.height - 1, px.y() + r); v += step) {
        const pcl::PointXYZ* row = &f[static_cast<std::size_t>(v) * k.width];
        for (int u = std::max(0, px.x() - r); u <= std::min(k.width - 1, px.x() + r); ++u) {
          const pcl::PointXYZ& p = row[u];
          if (!std::isfinite(p.z)) continue;
          if (ball) {
            const float dx = p.x - centre.x, dy = p.y - centre.y, dz = p.z - centre.z;
            if (!(dx * dx + dy * dy + dz * dz <= r2)) continue;
          }
          m.window.push_back(v * k.width + u);
        }
      }
      if (m.window.size() < 3) continue;
      if (pcl::computeMeanAndCovarianceMatrix(f, m.window, cov, centroid) < 3) continue;
      float eigenvalue = 0.0f;
      Eigen::Vector3f eigenvector;
      pcl::eigen33(cov, eigenvalue, eigenvector);
      Eigen::Vector3d n = eigenvector.cast<double>();
      if (n.dot(centroid.head<3>().cast<double>()) > 0.0) n = -n;
      m.result[static_cast<std::size_t>(i)] = n;
      found += n.allFinite() ? 1 : 0;
    }
    return found;
  }

  m.centres->clear();
  for (int i = 0; i < m.points; ++i) {
    const Eigen::Vector2i px = pixelOf(i);
    m.centres->push_back(px.y() * k.width + px.x());
  }
  m.integral.setNormalEstimationMethod(m.variant == PclVariant::IntegralImageCovariance
                                           ? pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal>::COVARIANCE_MATRIX
                                           : pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal>::AVERAGE_3D_GRADIENT);
  m.integral.setMaxDepthChangeFactor(0.02f);
  m.integral.setDepthDependentSmoothing(false);
  // The rectangle side in pixels that spans the ball's diameter.
  m.integral.setNormalSmoothingSize(static_cast<float>(2.0 * m.radius_m * k.fx / mean_depth));
  m.integral.setInputCloud(m.filtered);
  m.integral.setIndices(m.centres);
  m.integral.compute(m.normals);
  for (int i = 0; i < m.points && i < static_cast<int>(m.normals.size()); ++i) {
    const pcl::Normal& n = m.normals[static_cast<std::size_t>(i)];
    const Eigen::Vector3d nd(n.normal_x, n.normal_y, n.normal_z);
    if (!nd.allFinite()) continue;
    // PCL flips its normals towards the viewpoint (the origin) already.
    m.result[static_cast<std::size_t>(i)] = nd.normalized();
    ++found;
  }
  return found;
}

}  // namespace bath::cli
