#include "engine/limb_bend.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bath {
namespace {

constexpr double kBendSearch = 0.15;  // an elbow or knee lies at least this share of the limb from its ends

}  // namespace

Bend fitTwoLines(const std::vector<Eigen::Vector3d>& line, const std::vector<int>& count,
                 const std::vector<double>& at_px, std::size_t m, double thickness_px) {
  Bend best;
  if (m < 7) return best;
  // Prefix sums of weight, weighted point and weighted outer product.
  std::vector<double> sw(m + 1, 0.0);
  std::vector<Eigen::Vector3d> sp(m + 1, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> spp(m + 1, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < m; ++i) {
    const double wt = count[i];
    sw[i + 1] = sw[i] + wt;
    sp[i + 1] = sp[i] + wt * line[i];
    spp[i + 1] = spp[i] + wt * line[i] * line[i].transpose();
  }
  struct Piece {
    double residual;
    Eigen::Vector3d mean, dir;
  };
  auto piece = [&](std::size_t a, std::size_t b) {  // points a..b-1
    const double wt = sw[b] - sw[a];
    const Eigen::Vector3d mean = (sp[b] - sp[a]) / wt;
    const Eigen::Matrix3d cov = (spp[b] - spp[a]) / wt - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    Eigen::Vector3d dir = eig.eigenvectors().col(2);
    if (dir.dot(line[b - 1] - line[a]) < 0.0) dir = -dir;
    return Piece{wt * (cov.trace() - eig.eigenvalues()(2)), mean, dir};
  };
  const double end = at_px[m - 1];
  double least = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  Piece in{0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}, out = in;
  std::size_t first = 0;
  while (first < m && at_px[first] < thickness_px) ++first;
  for (std::size_t k = first + 3; k + 3 < m; ++k) {
    if (at_px[k] < kBendSearch * end || at_px[k] > (1.0 - kBendSearch) * end) continue;
    std::size_t a_end = k + 1, b_begin = k;
    while (a_end > first + 3 && at_px[a_end - 1] > at_px[k] - 0.5 * thickness_px) --a_end;
    while (b_begin + 3 < m && at_px[b_begin] < at_px[k] + 0.5 * thickness_px) ++b_begin;
    const Piece a = piece(first, a_end), b = piece(b_begin, m);
    if (a.residual + b.residual < least) {
      least = a.residual + b.residual;
      at = k;
      in = a;
      out = b;
    }
  }
  if (at == 0) return best;
  // Where the two lines pass nearest each other: the bend's point.
  const Eigen::Vector3d w0 = in.mean - out.mean;
  const double bb = in.dir.dot(out.dir), d = in.dir.dot(w0), e = out.dir.dot(w0);
  const double denom = 1.0 - bb * bb;
  Eigen::Vector3d meet = line[at];
  if (denom > 1e-6) {
    const double s = (bb * e - d) / denom, t = (e - bb * d) / denom;
    meet = 0.5 * ((in.mean + s * in.dir) + (out.mean + t * out.dir));
  }
  std::size_t nearest = at;
  for (std::size_t i = 0; i < m; ++i)
    if ((line[i] - meet).squaredNorm() < (line[nearest] - meet).squaredNorm()) nearest = i;
  best.found = true;
  best.at_px = at_px[nearest];
  best.deg = std::acos(std::clamp(bb, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  best.meet = meet;
  best.in = in.dir;
  best.out = out.dir;
  return best;
}

}  // namespace bath
