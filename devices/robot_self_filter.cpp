#include "devices/robot_self_filter.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bath {
namespace {

std::string format(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

template <class Seconds>
Clock::duration clockDuration(Seconds s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// The ring rule's keyframes sample every kRingStep-th pixel of every kRingStep-th row.
constexpr int kRingStep = 6;
constexpr std::size_t kRingMinSamples = 20;
constexpr int kEdge = 2;                // a ring sample's neighbours, this many pixels away ...
constexpr float kEdgeStep_m = 0.02f;  // ... must lie within this depth of it

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.u0, b.u0), std::min(a.v0, b.v0), std::max(a.u1, b.u1), std::max(a.v1, b.v1)};
}

}  // namespace

RobotSelfFilter::RobotSelfFilter(std::shared_ptr<const RobotModel> model, RobotSelfFilterConfig config)
    : model_(std::move(model)), config_(std::move(config)) {}

void RobotSelfFilter::recordPose(Clock::time_point stamp, const Pose& executed) {
  if (poses_.push(stamp, executed) && first_pose_ == Clock::time_point::max()) first_pose_ = stamp;
}

std::shared_ptr<DepthFrame> RobotSelfFilter::outputFrame() {
  // The mapper, the engine and a viewer hold a few at most; a bounded pool recycles the buffers
  // nobody holds any more (no allocation per frame once warm). A recycled frame's unobserved marks
  // are cleared where it had them; fillAcrossBand() sets this frame's.
  const std::size_t n = static_cast<std::size_t>(intrinsics_.width) * static_cast<std::size_t>(intrinsics_.height);
  for (Pooled& p : pool_) {
    if (p.frame.use_count() != 1) continue;
    if (p.frame->unobserved.size() != n) {
      p.frame->unobserved.assign(n, 0);
    } else if (!p.unobserved.empty()) {
      const std::size_t w = static_cast<std::size_t>(intrinsics_.width);
      std::fill(p.frame->unobserved.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(p.unobserved.v0) * w),
                p.frame->unobserved.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(p.unobserved.v1 + 1) * w),
                std::uint8_t{0});
    }
    p.unobserved = PixelRect{};
    return p.frame;
  }
  auto f = std::make_shared<DepthFrame>();
  f->unobserved.assign(n, 0);
  if (pool_.size() < 6) pool_.push_back({f, PixelRect{}});
  return f;
}

PixelRect RobotSelfFilter::fillAcrossBand(DepthFrame* f) {
  PixelRect marked;
  const PixelRect& now = span_rect_;
  if (now.empty()) return marked;
  const int w = intrinsics_.width;
  const std::vector<int>& row_u0 = span_u0_;
  const std::vector<int>& row_u1 = span_u1_;
  const auto max_step = static_cast<float>(config_.fill_max_step_m);
  // The surface beside a run: the first depth within a few pixels (an edge pixel may have none).
  constexpr int kLook = 3;
  for (int v = now.v0; v <= now.v1; ++v) {
    const std::size_t rv = static_cast<std::size_t>(v);
    const std::size_t row = rv * static_cast<std::size_t>(w);
    float* depth = f->depth_m.data() + row;
    std::uint8_t* unseen = f->unobserved.data() + row;
    const std::uint8_t* label = labels_.data() + row;
    const std::uint8_t* kept = remembered_.data() + row;
    for (int u = row_u0[rv]; u <= row_u1[rv];) {
      if (label[u] == kLabelBody || kept[u]) {
        ++u;
        continue;
      }
      const int a = u;
      while (u <= row_u1[rv] && label[u] != kLabelBody && !kept[u]) ++u;
      const int b = u - 1;  // [a, b]: hidden, no depth
      int l = a - 1, r = b + 1;
      while (l >= 0 && l > a - 1 - kLook && !std::isfinite(depth[l])) --l;
      while (r < w && r < b + 1 + kLook && !std::isfinite(depth[r])) ++r;
      if (b - a + 1 > config_.fill_max_px || l < 0 || r >= w || !std::isfinite(depth[l]) || !std::isfinite(depth[r]) ||
          !(std::abs(depth[l] - depth[r]) <= max_step)) {
        // Left for the columns: only their rows [v0, v1] over [a, b] need looking at.
        for (int x = a; x <= b; ++x) {
          column_v0_[static_cast<std::size_t>(x)] = std::min(column_v0_[static_cast<std::size_t>(x)], v);
          column_v1_[static_cast<std::size_t>(x)] = v;
        }
        continue;
      }
      const float zl = depth[l], zr = depth[r];
      const float slope = (zr - zl) / static_cast<float>(r - l);
      for (int x = l + 1; x < r; ++x) {
        if (std::isfinite(depth[x])) continue;
        depth[x] = zl + slope * static_cast<float>(x - l);
        unseen[x] = 1;
        ++stats_.filled_pixels;
      }
      if (marked.empty()) marked = {l + 1, v, r - 1, v};
      else marked = {std::min(marked.u0, l + 1), marked.v0, std::max(marked.u1, r - 1), v};
    }
  }
  // What a row could not bridge (the band runs along the row, or past the body's outline on one
  // side of it) is tried down its column: a band across the shoulder has body above and below it.
  const std::size_t sw = static_cast<std::size_t>(w);
  const int h = intrinsics_.height;
  for (int u = now.u0; u <= now.u1; ++u) {
    const std::size_t cu = static_cast<std::size_t>(u);
    const int col_v0 = column_v0_[cu], col_v1 = column_v1_[cu];
    column_v0_[cu] = h;
    column_v1_[cu] = -1;
    if (col_v1 < col_v0) continue;
    float* depth = f->depth_m.data() + cu;
    auto open = [&](int v) {
      const std::size_t i = static_cast<std::size_t>(v) * sw + cu;
      return labels_[i] != kLabelBody && !remembered_[i] && !std::isfinite(depth[static_cast<std::size_t>(v) * sw]);
    };
    for (int v = col_v0; v <= col_v1;) {
      if (!open(v)) {
        ++v;
        continue;
      }
      const int a = v;
      while (v <= now.v1 && open(v)) ++v;
      const int b = v - 1;
      if (b - a + 1 > config_.fill_max_px) continue;
      int t = a - 1, d = b + 1;
      while (t >= 0 && t > a - 1 - kLook && !std::isfinite(depth[static_cast<std::size_t>(t) * sw])) --t;
      while (d < h && d < b + 1 + kLook && !std::isfinite(depth[static_cast<std::size_t>(d) * sw])) ++d;
      if (t < 0 || d >= h) continue;
      const float zt = depth[static_cast<std::size_t>(t) * sw], zd = depth[static_cast<std::size_t>(d) * sw];
      if (!std::isfinite(zt) || !std::isfinite(zd) || !(std::abs(zt - zd) <= max_step)) continue;
      const float slope = (zd - zt) / static_cast<float>(d - t);
      for (int y = t + 1; y < d; ++y) {
        float& z = depth[static_cast<std::size_t>(y) * sw];
        if (std::isfinite(z)) continue;
        z = zt + slope * static_cast<float>(y - t);
        f->unobserved[static_cast<std::size_t>(y) * sw + cu] = 1;
        ++stats_.filled_pixels;
      }
      if (marked.empty()) marked = {u, t + 1, u, d - 1};
      else marked = {std::min(marked.u0, u), std::min(marked.v0, t + 1), std::max(marked.u1, u), std::max(marked.v1, d - 1)};
    }
  }
  return marked;
}

bool RobotSelfFilter::ringAgrees(const std::vector<float>& a, const std::vector<float>& b, RingMotion* motion) const {
  const int gw = (intrinsics_.width + kRingStep - 1) / kRingStep, gh = (intrinsics_.height + kRingStep - 1) / kRingStep;
  const double r = ring_r_px_ / kRingStep, cu = ring_cu_ / kRingStep, cv = ring_cv_ / kRingStep;
  const int g0 = std::max(0, static_cast<int>(std::floor(cv - r))), g1 = std::min(gh - 1, static_cast<int>(std::ceil(cv + r)));
  ring_diffs_.clear();
  ring_samples_.clear();
  for (int gv = g0; gv <= g1; ++gv) {
    const double dv = gv - cv;
    const double half = std::sqrt(std::max(0.0, r * r - dv * dv));
    const int u0 = std::max(0, static_cast<int>(std::ceil(cu - half))), u1 = std::min(gw - 1, static_cast<int>(std::floor(cu + half)));
    const float* pa = a.data() + static_cast<std::size_t>(gv) * static_cast<std::size_t>(gw);
    const float* pb = b.data() + static_cast<std::size_t>(gv) * static_cast<std::size_t>(gw);
    for (int gu = u0; gu <= u1; ++gu) {
      const float d = pb[gu] - pa[gu];
      if (!std::isfinite(d)) continue;  // either is hidden, at an edge or has no return
      ring_diffs_.push_back(d);
      ring_samples_.push_back(Eigen::Vector3f(static_cast<float>((gu - cu) * kRingStep), static_cast<float>(dv * kRingStep), d));
    }
  }
  *motion = RingMotion{};
  const std::size_t n = ring_diffs_.size();
  if (n < kRingMinSamples) return false;
  // How the skin moved: a plane through the depth differences (an offset and a tilt: breathing, a
  // slow sway), fitted to the samples near their median (the sensor's noise is heavy-tailed on a
  // curved back); then how far the samples stray from it (a part of the ring moving alone).
  auto mid = ring_diffs_.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(ring_diffs_.begin(), mid, ring_diffs_.end());
  const float median = *mid;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& q : ring_samples_) {
    if (!(std::abs(q.z() - median) <= static_cast<float>(config_.ring_max_motion_m))) continue;
    const Eigen::Vector3d x(1.0, q.x(), q.y());
    ata += x * x.transpose();
    atb += x * static_cast<double>(q.z());
  }
  const Eigen::Vector3d plane = ata(0, 0) >= static_cast<double>(kRingMinSamples) ? Eigen::Vector3d(ata.ldlt().solve(atb))
                                                                               : Eigen::Vector3d(median, 0.0, 0.0);
  // The stray: the median distance of the samples from the plane (half the ring within it).
  ring_diffs_.clear();
  for (const Eigen::Vector3f& q : ring_samples_)
    ring_diffs_.push_back(std::abs(q.z() - static_cast<float>(plane(0) + plane(1) * q.x() + plane(2) * q.y())));
  auto half = ring_diffs_.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(ring_diffs_.begin(), half, ring_diffs_.end());
  const double spread = *half;
  // The largest correction the plane makes inside the ring (at its rim).
  const double largest = std::abs(plane(0)) + ring_r_px_ * std::hypot(plane(1), plane(2));
  motion->offset_m = plane(0);
  motion->du_m = plane(1);
  motion->dv_m = plane(2);
  motion->moved_m = std::max(largest, spread);
  return plane.allFinite() && largest <= config_.ring_max_motion_m && spread <= config_.ring_spread_m;
}

void RobotSelfFilter::spansFromRaster() {
  const int w = intrinsics_.width, h = intrinsics_.height;
  if (!span_rect_.empty())
    for (int v = span_rect_.v0; v <= span_rect_.v1; ++v) {
      span_u0_[static_cast<std::size_t>(v)] = w;
      span_u1_[static_cast<std::size_t>(v)] = -1;
    }
  const PixelRect& r = raster_->rect();
  span_rect_ = PixelRect{};
  if (r.empty()) return;
  for (int hv = r.v0; hv <= r.v1; ++hv) {
    const int a = raster_->rowU0()[static_cast<std::size_t>(hv)], b = raster_->rowU1()[static_cast<std::size_t>(hv)];
    if (b < a) continue;
    for (int v = 2 * hv; v <= std::min(h - 1, 2 * hv + 1); ++v) {
      span_u0_[static_cast<std::size_t>(v)] = 2 * a;
      span_u1_[static_cast<std::size_t>(v)] = std::min(w - 1, 2 * b + 1);
    }
  }
  span_rect_ = {2 * r.u0, 2 * r.v0, std::min(w - 1, 2 * r.u1 + 1), std::min(h - 1, 2 * r.v1 + 1)};
}

void RobotSelfFilter::updateRing(const DepthFrame& frame) {
  if (!config_.ring_check) return;
  if (!keys_.empty() && frame.stamp - keys_.back().stamp < clockDuration(config_.ring_keyframe_period_s)) return;
  const int w = intrinsics_.width, h = intrinsics_.height;
  const int gw = (w + kRingStep - 1) / kRingStep, gh = (h + kRingStep - 1) / kRingStep;
  // Keyframes older than ring_max_age_s are dropped (their buffer is reused for the new one).
  std::vector<float> depth;
  const Clock::duration max_age = clockDuration(config_.ring_max_age_s);
  while (!keys_.empty() && (frame.stamp - keys_.front().stamp > max_age || frame.stamp < keys_.front().stamp)) {
    depth = std::move(keys_.front().depth);
    keys_.erase(keys_.begin());
  }
  depth.resize(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh));
  for (int gv = 0; gv < gh; ++gv) {
    const std::size_t row = static_cast<std::size_t>(gv * kRingStep) * static_cast<std::size_t>(w);
    float* out = depth.data() + static_cast<std::size_t>(gv) * static_cast<std::size_t>(gw);
    for (int gu = 0; gu < gw; ++gu) {
      const int u = gu * kRingStep, v = gv * kRingStep;
      const std::size_t i = row + static_cast<std::size_t>(u);
      const float d = frame.depth_m[i], m = modelAt(u, v);
      // Not skin: hidden by the arm, or at a depth edge (the body's outline, the arm's edge), where
      // the sensor's lateral noise flips a pixel between the two sides from frame to frame.
      bool skin = !(std::isfinite(m) && !(d < m)) && std::isfinite(d) && u >= kEdge && v >= kEdge && u + kEdge < w &&
                  v + kEdge < h;
      if (skin)
        for (const std::size_t j : {i - kEdge, i + kEdge, i - kEdge * static_cast<std::size_t>(w), i + kEdge * static_cast<std::size_t>(w)})
          skin = skin && std::abs(frame.depth_m[j] - d) <= kEdgeStep_m;
      out[gu] = skin ? d : std::numeric_limits<float>::quiet_NaN();
    }
  }
  keys_.push_back({frame.stamp, std::move(depth)});
  // Since when the ring has agreed with the newest keyframe: walking back, every keyframe must. The
  // chain keeps how the skin moved since each (the correction its memory gets), oldest first.
  ring_trusted_since_ = keys_.back().stamp;
  ring_chain_.clear();
  ring_chain_.push_back({keys_.back().stamp, RingMotion{}});
  for (std::size_t j = keys_.size() - 1; j-- > 0;) {
    RingMotion motion;
    if (!ringAgrees(keys_[j].depth, keys_.back().depth, &motion)) {
      ring_moved_m_ = motion.moved_m;
      break;
    }
    ring_trusted_since_ = keys_[j].stamp;
    ring_chain_.push_back({keys_[j].stamp, motion});
  }
  std::reverse(ring_chain_.begin(), ring_chain_.end());
}

SelfFilterResult RobotSelfFilter::filter(const DepthFramePtr& frame) {
  SelfFilterResult out;
  if (!frame || !frame->intrinsics.plausible() ||
      frame->depth_m.size() != static_cast<std::size_t>(frame->width()) * static_cast<std::size_t>(frame->height())) {
    out.reason = "self-filter: the frame has no usable image";
    return out;
  }
  const PoseAtStamp at = poses_.at(frame->stamp);
  switch (at.status) {
    case PoseLookup::Empty: out.reason = "self-filter: no robot pose known yet, so the arm cannot be masked"; return out;
    case PoseLookup::TooOld:
      // A frame from just before the first pose (the engine's first cycle) takes the nearest pose,
      // with the same limit as a pose older than the frame.
      if (at.lag_s > config_.max_pose_lag_s) {
        out.reason = format("self-filter: the oldest robot pose kept is %.2f s newer than the frame (at most %.2f s)",
                            at.lag_s, config_.max_pose_lag_s);
        // Taken before the first pose the filter was ever given (the engine had not started): a
        // frame from before the stream, not a late pose; it is not used and is no fault.
        out.skip = frame->stamp < first_pose_;
        return out;
      }
      break;
    case PoseLookup::Extrapolated:
      if (at.lag_s > config_.max_pose_lag_s) {
        out.reason = format("self-filter: the newest robot pose is %.2f s older than the frame (at most %.2f s)", at.lag_s,
                            config_.max_pose_lag_s);
        return out;
      }
      break;
    case PoseLookup::Interpolated: break;
  }
  const Intrinsics& k = frame->intrinsics;
  const std::size_t n = frame->depth_m.size();
  if (!raster_ || k.width != intrinsics_.width || k.height != intrinsics_.height || k.fx != intrinsics_.fx ||
      k.fy != intrinsics_.fy || k.cx != intrinsics_.cx || k.cy != intrinsics_.cy) {
    intrinsics_ = k;
    Intrinsics coarse = k;
    coarse.width = (k.width + 1) / 2;
    coarse.height = (k.height + 1) / 2;
    coarse.fx = k.fx / 2.0;
    coarse.fy = k.fy / 2.0;
    coarse.cx = (k.cx - 0.5) / 2.0;  // a coarse pixel's centre lies between its two camera pixels
    coarse.cy = (k.cy - 0.5) / 2.0;
    raster_ = std::make_unique<RobotRaster>(coarse);
    span_u0_.assign(static_cast<std::size_t>(k.height), k.width);
    span_u1_.assign(static_cast<std::size_t>(k.height), -1);
    span_rect_ = PixelRect{};
    labels_.assign(n, kLabelBody);
    remembered_.assign(n, 0);
    memory_m_.assign(n, std::numeric_limits<float>::quiet_NaN());
    hidden_since_.assign(n, Clock::time_point{});
    labelled_ = PixelRect{};
    labelled_u0_.assign(static_cast<std::size_t>(k.height), k.width);
    labelled_u1_.assign(static_cast<std::size_t>(k.height), -1);
    column_v0_.assign(static_cast<std::size_t>(k.width), k.height);
    column_v1_.assign(static_cast<std::size_t>(k.width), -1);
    previous_.reset();
    have_drawn_ = false;
    keys_.clear();
    ring_trusted_since_ = Clock::time_point::max();
  }
  Pose tool;
  const Eigen::Isometry3d base_to_camera = config_.camera_to_base.inverse();
  tool.position = base_to_camera * at.pose.position;
  tool.orientation = Eigen::Quaterniond(base_to_camera.linear() * at.pose.rotation());
  // An arm that has not moved since the last frame (holding) is not drawn again.
  if (!have_drawn_ || tool.position != drawn_.position || !tool.orientation.coeffs().isApprox(drawn_.orientation.coeffs(), 0.0)) {
    raster_->draw(*model_, solvePosture(*model_, config_.mount, tool), config_.padding_a_per_m, config_.padding_c_m, false,
                  1.0 / std::min(k.fx, k.fy));
    spansFromRaster();
    drawn_ = tool;
    have_drawn_ = true;
  }
  // The ring rule's disk: round the tool's axis where the camera sees it, at the tool's depth.
  if (tool.position.z() > 0.05) {
    ring_cu_ = k.fx * tool.position.x() / tool.position.z() + k.cx;
    ring_cv_ = k.fy * tool.position.y() / tool.position.z() + k.cy;
    ring_r_px_ = config_.ring_radius_m * k.fx / tool.position.z();
  } else {
    ring_r_px_ = 0.0;
  }
  updateRing(*frame);

  const std::shared_ptr<DepthFrame> f = outputFrame();
  f->intrinsics = k;
  f->stamp = frame->stamp;
  f->sequence = frame->sequence;
  f->truth = frame->truth;
  f->depth_step_per_m2 = frame->depth_step_per_m2;
  f->frame_id = frame->frame_id;
  f->source_stamp_ns = frame->source_stamp_ns;
  f->depth_m.assign(frame->depth_m.begin(), frame->depth_m.end());

  const bool have_previous = previous_ && previous_->depth_m.size() == n;
  const Clock::time_point last_seen = have_previous ? previous_->stamp : frame->stamp;
  const float band = static_cast<float>(config_.shadow_band_m);
  // The age limit as a clock duration: one integer comparison per hidden pixel.
  const Clock::duration max_age_d = clockDuration(config_.memory_max_age_s);
  // The ring rule: near the tool, memory stored since the ring last moved is kept up to ring_max_age_s.
  const bool ring_on = config_.ring_check && ring_trusted_since_ <= frame->stamp;
  const Clock::duration ring_max_d = clockDuration(config_.ring_max_age_s);
  const double ring_r2 = ring_r_px_ * ring_r_px_;
  chain_cached_at_ = Clock::time_point::min();
  stats_ = {};
  if (ring_on) stats_.ring_still_s = seconds(frame->stamp - ring_trusted_since_);
  const PixelRect& now = span_rect_;
  const PixelRect pass = unite(labelled_, now);
  const std::vector<int>& row_u0 = span_u0_;
  const std::vector<int>& row_u1 = span_u1_;
  // Raw pointers and local counts: the stores through the label bytes could alias anything, and
  // the compiler would reload every vector's data pointer per pixel.
  const float* in = frame->depth_m.data();
  const float* seen_before = have_previous ? previous_->depth_m.data() : nullptr;
  float* out_depth = f->depth_m.data();
  std::uint8_t* lab = labels_.data();
  std::uint8_t* rem = remembered_.data();
  float* mem = memory_m_.data();
  Clock::time_point* since = hidden_since_.data();
  const float* coarse = raster_->depth_m().data();
  const std::size_t coarse_w = static_cast<std::size_t>(raster_->intrinsics().width);
  const Clock::time_point stamp = frame->stamp;
  std::size_t robot_n = 0, shadow_n = 0, remembered_n = 0, extended_n = 0;
  for (int v = pass.v0; v <= pass.v1 && !pass.empty(); ++v) {
    // This row's pixels under the model now, and those labelled in the previous frame (to unlabel).
    const std::size_t rv = static_cast<std::size_t>(v);
    const int a = std::min(row_u0[rv], labelled_u0_[rv]), b = std::max(row_u1[rv], labelled_u1_[rv]);
    labelled_u0_[rv] = row_u0[rv];
    labelled_u1_[rv] = row_u1[rv];
    const float* model_row = coarse + (rv >> 1) * coarse_w;
    const std::size_t row = rv * static_cast<std::size_t>(k.width);
    for (int u = a; u <= b; ++u) {
      const std::size_t i = row + static_cast<std::size_t>(u);
      const float m = model_row[u >> 1];
      const float d = in[i];
      std::uint8_t label = kLabelBody;
      if (std::isfinite(m) && !(d < m)) label = d > m + band ? kLabelShadow : kLabelRobot;  // no return: robot
      const std::uint8_t before = lab[i];
      lab[i] = label;
      rem[i] = 0;
      if (label == kLabelBody) continue;
      if (label == kLabelRobot) ++robot_n;
      else ++shadow_n;
      if (before == kLabelBody) {
        // Hidden from now on: it keeps what the previous frame saw there.
        mem[i] = seen_before ? seen_before[i] : std::numeric_limits<float>::quiet_NaN();
        since[i] = last_seen;
      }
      float kept = mem[i];
      const Clock::time_point hidden_at = since[i];
      bool young = stamp - hidden_at <= max_age_d;
      if (ring_on && std::isfinite(kept) && hidden_at >= ring_trusted_since_ && stamp - hidden_at <= ring_max_d) {
        // Near the tool, memory stored since the ring last moved: corrected by how the skin round
        // it moved since then (the keyframe at or just before it was stored), and kept up to
        // ring_max_age_s.
        const double du = u - ring_cu_, dv = v - ring_cv_;
        if (du * du + dv * dv <= ring_r2) {
          if (hidden_at != chain_cached_at_) {
            chain_cached_at_ = hidden_at;
            auto it = std::upper_bound(ring_chain_.begin(), ring_chain_.end(), hidden_at,
                                       [](Clock::time_point t, const RingLink& l) { return t < l.stamp; });
            chain_cached_ = it == ring_chain_.begin() ? ring_chain_.front().motion : std::prev(it)->motion;
          }
          kept += static_cast<float>(chain_cached_.offset_m + chain_cached_.du_m * du + chain_cached_.dv_m * dv);
          extended_n += !young;
          young = true;
        }
      }
      if (std::isfinite(kept) && young) {
        out_depth[i] = kept;
        rem[i] = 1;
        ++remembered_n;
      } else {
        out_depth[i] = DepthFrame::kNoReturn;
      }
    }
  }
  stats_.robot_pixels = robot_n;
  stats_.shadow_pixels = shadow_n;
  stats_.remembered_pixels = remembered_n;
  stats_.ring_extended_pixels = extended_n;
  const PixelRect filled = fillAcrossBand(f.get());
  for (Pooled& p : pool_)
    if (p.frame == f) p.unobserved = filled;
  labelled_ = now;
  previous_ = frame;
  newest_ = f;
  out.frame = f;
  out.ok = true;
  return out;
}

HiddenWindow RobotSelfFilter::checkWindow(const Pose& target, double standoff_m) const {
  HiddenWindow w;
  if (!newest_ || labels_.empty()) return w;
  const Intrinsics& k = intrinsics_;
  const Eigen::Vector3d surface_base = target.position + standoff_m * target.rotation().col(2);
  const Eigen::Vector3d p = config_.camera_to_base.inverse() * surface_base;
  if (!(p.z() > 0.05) || !p.allFinite()) return w;
  const double uc = k.fx * p.x() / p.z() + k.cx, vc = k.fy * p.y() / p.z() + k.cy;
  const int r = std::clamp(static_cast<int>(std::lround(config_.window_radius_m * k.fx / p.z())), 1, 40);
  const long cu = std::lround(uc), cv = std::lround(vc);
  std::size_t total = 0, hidden = 0, remembered = 0, expired = 0;
  double oldest = 0.0;
  const double max_age = config_.memory_max_age_s;
  for (long v = cv - r; v <= cv + r; ++v) {
    if (v < 0 || v >= k.height) continue;
    for (long u = cu - r; u <= cu + r; ++u) {
      if (u < 0 || u >= k.width || (u - cu) * (u - cu) + (v - cv) * (v - cv) > static_cast<long>(r) * r) continue;
      ++total;
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(u);
      if (labels_[i] == kLabelBody) continue;
      ++hidden;
      const double age = seconds(newest_->stamp - hidden_since_[i]);
      oldest = std::max(oldest, age);
      if (remembered_[i]) ++remembered;
      else if (age > max_age) ++expired;
    }
  }
  if (total == 0) return w;
  const double t = static_cast<double>(total);
  w.hidden_fraction = static_cast<double>(hidden) / t;
  w.remembered_fraction = static_cast<double>(remembered) / t;
  w.oldest_hidden_s = oldest;
  if (static_cast<double>(expired) / t > config_.max_expired_fraction) {
    w.ok = false;
    if (!config_.ring_check) {
      w.reason = format("hidden by the arm for %.1f s (the surface memory keeps %.1f s)", oldest, max_age);
    } else if (ring_trusted_since_ > newest_->stamp - clockDuration(oldest) && ring_trusted_since_ <= newest_->stamp &&
               oldest <= config_.ring_max_age_s) {
      w.reason = format("hidden by the arm for %.1f s and the skin round it moved %.0f mm since (the surface memory "
                        "keeps %.1f s, up to %.1f s while the skin keeps still)",
                        oldest, 1000.0 * ring_moved_m_, max_age, config_.ring_max_age_s);
    } else {
      w.reason = format("hidden by the arm for %.1f s (the surface memory keeps %.1f s, up to %.1f s while the skin keeps "
                        "still)",
                        oldest, max_age, config_.ring_max_age_s);
    }
  } else if (w.remembered_fraction > config_.max_remembered_fraction) {
    w.ok = false;
    w.reason = format("hidden by the arm: %.0f %% of the window would come from memory (at most %.0f %%)",
                      100.0 * w.remembered_fraction, 100.0 * config_.max_remembered_fraction);
  }
  return w;
}

}  // namespace bath
