// The only translation unit that includes PCL: the reference implementation the benchmark beats.
#include "cli/pcl_baseline.h"

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/filters/passthrough.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bath::cli {

std::string pclVariantName(PclVariant variant) {
  switch (variant) {
    case PclVariant::CovarianceWindows: return "PCL PassThrough + computeMeanAndCovarianceMatrix/eigen33 per window";
    case PclVariant::IntegralImageCovariance: return "PCL PassThrough + IntegralImageNormalEstimation (COVARIANCE_MATRIX)";
    case PclVariant::IntegralImageAverage3DGradient:
      return "PCL PassThrough + IntegralImageNormalEstimation (AVERAGE_3D_GRADIENT)";
  }
  return "PCL";
}

struct PclBaseline::Impl {
  PclVariant variant;
  Eigen::Vector3d box_min, box_max;
  double radius_m;
  int points;
  CanonicalPath path;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ>::Ptr pass_x{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ>::Ptr pass_y{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ>::Ptr filtered{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal> normals;
  // true: keep the removed indices, which setKeepOrganized needs (PCL warns otherwise).
  pcl::PassThrough<pcl::PointXYZ> pass{true};
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> integral;
  pcl::Indices window;
  pcl::IndicesPtr centres{new pcl::Indices};
  std::vector<Eigen::Vector3d> result;

  void passThrough(const pcl::PointCloud<pcl::PointXYZ>::Ptr& in, const char* field, double lo, double hi,
                   pcl::PointCloud<pcl::PointXYZ>& out) {
    pass.setInputCloud(in);
    pass.setFilterFieldName(field);
    pass.setFilterLimits(static_cast<float>(lo), static_cast<float>(hi));
    pass.setKeepOrganized(true);  // the image structure is what the windows need
    pass.filter(out);
  }
};

PclBaseline::PclBaseline(PclVariant variant, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max,
                         double window_radius_m, int points, CanonicalPath path)
    : impl_(std::make_unique<Impl>()) {
  impl_->variant = variant;
  impl_->box_min = box_min;
  impl_->box_max = box_max;
  impl_->radius_m = window_radius_m;
  impl_->points = points;
  impl_->path = std::move(path);
  impl_->result.assign(static_cast<std::size_t>(points), Eigen::Vector3d::Constant(std::nan("")));
}

PclBaseline::~PclBaseline() = default;

Eigen::Vector3d PclBaseline::normal(int i) const { return impl_->result[static_cast<std::size_t>(i)]; }

int PclBaseline::run(const DepthFrame& frame) {
  Impl& m = *impl_;
  const Intrinsics& k = frame.intrinsics;
  // Organized cloud from the depth image, NaN where there is no return.
  pcl::PointCloud<pcl::PointXYZ>& cloud = *m.cloud;
  cloud.width = static_cast<std::uint32_t>(k.width);
  cloud.height = static_cast<std::uint32_t>(k.height);
  cloud.is_dense = false;
  cloud.resize(static_cast<std::size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const float z = frame.at(u, v);
      pcl::PointXYZ& p = cloud[static_cast<std::size_t>(v) * k.width + u];
      p.x = static_cast<float>((u - k.cx) / k.fx) * z;
      p.y = static_cast<float>((v - k.cy) / k.fy) * z;
      p.z = z;
    }
  // The paper's Cartesian filter.
  m.passThrough(m.cloud, "z", m.box_min.z(), m.box_max.z(), *m.pass_x);
  m.passThrough(m.pass_x, "x", m.box_min.x(), m.box_max.x(), *m.pass_y);
  m.passThrough(m.pass_y, "y", m.box_min.y(), m.box_max.y(), *m.filtered);
  const pcl::PointCloud<pcl::PointXYZ>& f = *m.filtered;

  // Bounding box of the valid pixels, and their median depth for the window size.
  int u_min = k.width, u_max = -1, v_min = k.height, v_max = -1;
  double depth_sum = 0.0;
  int count = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u)
      if (std::isfinite(f[static_cast<std::size_t>(v) * k.width + u].z)) {
        u_min = std::min(u_min, u);
        u_max = std::max(u_max, u);
        v_min = std::min(v_min, v);
        v_max = std::max(v_max, v);
        depth_sum += f[static_cast<std::size_t>(v) * k.width + u].z;
        ++count;
      }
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
  if (m.variant == PclVariant::CovarianceWindows) {
    Eigen::Matrix3f cov;
    Eigen::Vector4f centroid;
    for (int i = 0; i < m.points; ++i) {
      const Eigen::Vector2i px = pixelOf(i);
      const float zc = f[static_cast<std::size_t>(px.y()) * k.width + px.x()].z;
      const double z = std::isfinite(zc) ? zc : mean_depth;
      const int r = std::max(1, static_cast<int>(std::ceil(m.radius_m * k.fx / z)));
      m.window.clear();
      for (int v = std::max(0, px.y() - r); v <= std::min(k.height - 1, px.y() + r); ++v)
        for (int u = std::max(0, px.x() - r); u <= std::min(k.width - 1, px.x() + r); ++u) {
          const int idx = v * k.width + u;
          if (std::isfinite(f[static_cast<std::size_t>(idx)].z)) m.window.push_back(idx);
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
  // The rectangle side in pixels that spans the same surface window.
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
