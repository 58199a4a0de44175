// The `back` preset: a torso seen from behind, with a seat below the hips, arms beside the body and
// a wall or a room behind. How it decides, stage by stage:
//   1. Only depth facing the camera counts (markFacing): the top of a seat seen from above, the
//      underside of the buttocks and the flanks turning away are steep to the viewing ray, so the
//      body comes apart from the stool below it and from arms hanging beside it, whatever the noise
//      does to the depth steps there.
//   2. Connected surfaces of that depth; the one that held the back in the previous frame is kept
//      while it still holds a good part of it (the region follows the person, not the noise), else
//      the largest one near the nearest sizeable surface.
//   3. Per row the run through the body's centre line; rows narrower than a fraction of the median
//      width split the body into bands (head and neck above, a seat below), and the band the back
//      was in (or the largest) is kept.
//   3b. Arms hanging apart from the body are runs of their own below the armpits, but above them the
//      upper arms join the shoulders' rows, which then jump to half as wide again. From that row up,
//      each row is held to the torso's sides just below it; the row moves by at most one per frame,
//      so the cut does not flicker with the noise at the armpit.
//   4. A plausibility judgement in metres: width, height and roundness (a torso is rounded across,
//      walls, boxes and seats are flat). What fails is reported as "no back found" with the reason.
#include "engine/segmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

namespace bath {
namespace {

// Narrow rows in a row that end a band; one narrow row (a hole across the middle) does not.
constexpr int kBandGapRows = 2;
// Holes this wide inside a row's run are bridged, so one missing return does not halve the row.
constexpr int kBridgePx = 2;
// The previous back must make up this share of a surface for it to be chosen again.
constexpr double kKeepOverlapFraction = 0.3;
// Armpits: a row this much wider than the rows below it, with most of the rows just above as wide,
// is where the upper arms join. The torso widens gradually towards the shoulder blades; the arms
// add two arm-widths at once (1.6 times on the simulated person).
constexpr double kArmpitJump = 1.3;
constexpr int kArmpitReferenceRows = 8;  // rows below, for the torso's width and sides
constexpr int kArmpitConfirmRows = 4;    // rows above, of which three must be as wide
// Rows just below the armpit row found are still partly arm (the gap under the arm is a few pixels,
// bridged or not with the noise): they are held to the sides too, which come from below them.
constexpr int kArmpitTransitionRows = 4;
// A row wider than the rows round it by this much is an arm touching the torso there.
constexpr double kSpikeJump = 1.2;
constexpr int kSpikeNeighbourRows = 4;  // rows on each side

double medianOf(std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

void Segmenter::markFacing(const DepthFrame& frame) {
  const int w = frame.width(), h = frame.height();
  const auto n = static_cast<std::size_t>(w) * h;
  facing_.resize(n);
  const float* depth = frame.depth_m.data();
  const double tan_max = std::tan(std::clamp(config_.back_max_tilt_deg, 1.0, 89.0) * std::numbers::pi / 180.0);
  // A step of the depth over two pixels, against what a surface tilted by the limit gives there.
  const auto ku = static_cast<float>(2.0 * tan_max / frame.intrinsics.fx);
  const auto kv = static_cast<float>(2.0 * tan_max / frame.intrinsics.fy);
  const auto near_m = static_cast<float>(config_.near_m), far_m = static_cast<float>(config_.far_m);
  // Two depth steps of slack: structured-light sensors report depth in steps growing with z^2
  // (about 1 cm at 1.8 m), so a facing surface can jump two of them between samples. Frames that do
  // not say their step (PCD files, the simulator) get that of the coarsest common sensor.
  const float quantum = 2.0f * std::max(frame.depth_step_per_m2, kStructuredLightDepthStepPerM2);
  std::fill(facing_.begin(), facing_.end(), std::uint8_t{0});
  for (int v = 2; v < h - 2; ++v) {
    const float* row = depth + static_cast<std::size_t>(v) * w;
    const float* up = row - 2 * static_cast<std::ptrdiff_t>(w);
    const float* down = row + 2 * static_cast<std::ptrdiff_t>(w);
    std::uint8_t* out = facing_.data() + static_cast<std::size_t>(v) * w;
    for (int u = 2; u < w - 2; ++u) {
      const float z = row[u];
      if (!(z >= near_m && z <= far_m)) continue;
      // The gentler side of each direction: at the body's outline one side is the wall behind,
      // the other the body itself. Comparisons with NaN are false, so a hole counts as steep.
      const float slack = quantum * z * z;
      const float lu = ku * z + slack, lv = kv * z + slack;
      const bool flat_u = std::abs(row[u + 2] - z) <= lu || std::abs(z - row[u - 2]) <= lu;
      const bool flat_v = std::abs(down[u] - z) <= lv || std::abs(z - up[u]) <= lv;
      out[u] = static_cast<std::uint8_t>(flat_u && flat_v);
    }
  }
}

int Segmenter::chooseBackComponent(const DepthFrame& frame) {
  const int w = frame.width();
  const int h = frame.height();
  const auto n = static_cast<std::size_t>(w) * h;
  std::fill(labels_.begin(), labels_.end(), 0);
  component_sizes_.clear();
  component_sizes_.push_back(0);  // label 0 = unlabelled
  component_depth_m_.clear();
  component_depth_m_.push_back(0.0);
  const float* depth = frame.depth_m.data();
  const std::uint8_t* facing = facing_.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (labels_[i] != 0 || facing[i] == 0) continue;
    const int label = static_cast<int>(component_sizes_.size());
    const int reached = floodFill(frame, static_cast<int>(i), label, 0, 0, w - 1, h - 1, facing);
    double sum = 0.0;
    for (int t = 0; t < reached; ++t) sum += depth[queue_[static_cast<std::size_t>(t)]];
    component_sizes_.push_back(reached);
    component_depth_m_.push_back(sum / reached);
  }
  const int sizeable = std::max(config_.min_pixels, static_cast<int>(n / 50));
  // Where the back was: the surface holding most of last frame's region, if it holds enough of it.
  if (previous_back_count_ > 0) {
    component_overlap_.assign(component_sizes_.size(), 0);
    const PixelBox& box = out_.bbox;
    for (int v = box.v_min; v <= box.v_max; ++v)
      for (int u = box.u_min; u <= box.u_max; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (out_.mask[i] != 0) ++component_overlap_[static_cast<std::size_t>(labels_[i])];
      }
    int best = 0;
    for (std::size_t c = 1; c < component_overlap_.size(); ++c)
      if (component_overlap_[c] > component_overlap_[static_cast<std::size_t>(best)]) best = static_cast<int>(c);
    if (best != 0 && component_sizes_[static_cast<std::size_t>(best)] >= sizeable &&
        component_overlap_[static_cast<std::size_t>(best)] >= kKeepOverlapFraction * previous_back_count_)
      return best;
  }
  // "Near": within half a metre of the nearest sizeable surface. The wall behind a person is often the
  // largest surface of all, so size alone would pick it.
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t c = 1; c < component_sizes_.size(); ++c)
    if (component_sizes_[c] >= sizeable) nearest = std::min(nearest, component_depth_m_[c]);
  int chosen = 0;
  for (std::size_t c = 1; c < component_sizes_.size(); ++c) {
    if (component_sizes_[c] < sizeable || component_depth_m_[c] > nearest + 0.5) continue;
    if (chosen == 0 || component_sizes_[c] > component_sizes_[static_cast<std::size_t>(chosen)]) chosen = static_cast<int>(c);
  }
  return chosen;
}

void Segmenter::keepTorsoRows(const DepthFrame& frame, int chosen) {
  const int w = frame.width();
  const int h = frame.height();
  const float* depth = frame.depth_m.data();
  // Column of the body's centre line.
  double sum_u = 0.0;
  for (int v = 0; v < h; ++v) {  // row by row: the same sum in the same order, no division per pixel
    const int* row = labels_.data() + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u)
      if (row[u] == chosen) sum_u += static_cast<double>(u);
  }
  const int centre_u = static_cast<int>(std::lround(sum_u / component_sizes_[static_cast<std::size_t>(chosen)]));
  // Per row keep the run that holds the centre line (or the run nearest to it): arms hanging apart
  // from the torso are separate runs and fall away.
  widths_.clear();
  for (int v = 0; v < h; ++v) {
    const int* row = labels_.data() + static_cast<std::size_t>(v) * w;
    int best_first = 0, best_last = -1, best_distance = w + 1;
    for (int u = 0; u < w;) {
      if (row[u] != chosen) {
        ++u;
        continue;
      }
      const int first = u;
      int last = u;
      // Up to kBridgePx unlabelled pixels (no usable facing depth) inside the run are bridged.
      while (u < w) {
        if (row[u] == chosen) {
          last = u++;
          continue;
        }
        int gap_end = u;
        while (gap_end < w && gap_end - u < kBridgePx && row[gap_end] == 0) ++gap_end;
        if (gap_end < w && gap_end - u <= kBridgePx && row[gap_end] == chosen) u = gap_end;
        else break;
      }
      const int distance = centre_u < first ? first - centre_u : (centre_u > last ? centre_u - last : 0);
      if (distance < best_distance) {
        best_distance = distance;
        best_first = first;
        best_last = last;
      }
    }
    row_first_[static_cast<std::size_t>(v)] = best_first;
    row_last_[static_cast<std::size_t>(v)] = best_last;
    if (best_last >= best_first) widths_.push_back(best_last - best_first + 1);
  }
  if (widths_.empty()) return;
  std::nth_element(widths_.begin(), widths_.begin() + static_cast<std::ptrdiff_t>(widths_.size() / 2), widths_.end());
  const double min_width = config_.torso_min_width_fraction * widths_[widths_.size() / 2];
  auto wide = [&](int v) {
    return row_last_[static_cast<std::size_t>(v)] - row_first_[static_cast<std::size_t>(v)] + 1 >= min_width;
  };
  // Bands of wide rows; kBandGapRows narrow rows in a row end one. Head and neck above the shoulders
  // and a seat below the hips are bands of their own (or no band), the torso is the band the back
  // was in last frame, else the one with the most rows.
  int best_top = -1, best_bottom = -1, best_score = -1;
  for (int v = 0; v < h;) {
    if (!wide(v)) {
      ++v;
      continue;
    }
    const int top = v;
    int bottom = v, narrow = 0;
    for (++v; v < h && narrow < kBandGapRows; ++v) {
      if (wide(v)) {
        bottom = v;
        narrow = 0;
      } else {
        ++narrow;
      }
    }
    v = bottom + 1;
    int score = bottom - top + 1;
    if (previous_back_count_ > 0) {
      const int overlap = std::min(bottom, previous_bottom_) - std::max(top, previous_top_) + 1;
      score = std::max(overlap, 0) * h + score;  // overlap first, length breaks ties
    }
    if (score > best_score) {
      best_score = score;
      best_top = top;
      best_bottom = bottom;
    }
  }
  if (best_top < 0) return;
  cutArmsAtShoulders(best_top, best_bottom);
  cutArmSpikes(best_top, best_bottom);
  row_depth_m_.assign(static_cast<std::size_t>(h), 0.0);
  for (int v = best_top; v <= best_bottom; ++v) {
    const int* lrow = labels_.data() + static_cast<std::size_t>(v) * w;
    const float* drow = depth + static_cast<std::size_t>(v) * w;
    std::uint8_t* mrow = out_.mask.data() + static_cast<std::size_t>(v) * w;
    double sum = 0.0;
    int count = 0;
    for (int u = row_first_[static_cast<std::size_t>(v)]; u <= row_last_[static_cast<std::size_t>(v)]; ++u) {
      if (lrow[u] != chosen) continue;  // a bridged hole stays out of the mask
      mrow[u] = 1;
      sum += drow[u];
      ++count;
    }
    row_depth_m_[static_cast<std::size_t>(v)] = count > 0 ? sum / count : 0.0;
  }
  band_top_ = best_top;
  band_bottom_ = best_bottom;
}

void Segmenter::cutArmsAtShoulders(int top, int bottom) {
  armpit_row_ = -1;
  const auto first = [&](int v) { return row_first_[static_cast<std::size_t>(v)]; };
  const auto last = [&](int v) { return row_last_[static_cast<std::size_t>(v)]; };
  const auto width = [&](int v) { return last(v) - first(v) + 1; };
  int ref[kArmpitReferenceRows];
  // Median over the kArmpitReferenceRows rows from v + 1 + skip down of f(row).
  const auto medianBelow = [&](int v, auto f, int skip = 0) {
    for (int i = 0; i < kArmpitReferenceRows; ++i) ref[i] = f(v + 1 + skip + i);
    std::nth_element(ref, ref + kArmpitReferenceRows / 2, ref + kArmpitReferenceRows);
    return ref[kArmpitReferenceRows / 2];
  };
  // Upwards from the band's middle: the armpits lie in its upper half.
  int found = -1;
  for (int v = std::min((top + bottom) / 2, bottom - kArmpitReferenceRows - kArmpitTransitionRows); v >= top + kArmpitConfirmRows;
       --v) {
    const double limit = kArmpitJump * medianBelow(v, width);
    if (width(v) <= limit) continue;
    int confirmed = 0;
    for (int i = 1; i <= kArmpitConfirmRows; ++i) confirmed += width(v - i) > limit ? 1 : 0;
    if (confirmed >= kArmpitConfirmRows - 1) {
      found = v;
      break;
    }
  }
  // The row follows last frame's by at most one per frame; without a new finding it stays where it was.
  int row = found;
  if (previous_back_count_ > 0 && previous_armpit_row_ >= 0) {
    row = found < 0 ? previous_armpit_row_ : previous_armpit_row_ + std::clamp(found - previous_armpit_row_, -1, 1);
  }
  if (row < top || row > bottom - kArmpitReferenceRows - kArmpitTransitionRows) return;
  armpit_row_ = row;
  const int side_first = medianBelow(row, first, kArmpitTransitionRows);
  const int side_last = medianBelow(row, last, kArmpitTransitionRows);
  const auto hold = [&](int v) {
    row_first_[static_cast<std::size_t>(v)] = std::max(first(v), side_first);
    row_last_[static_cast<std::size_t>(v)] = std::min(last(v), side_last);
  };
  for (int v = top; v <= row + kArmpitTransitionRows; ++v) hold(v);
}

void Segmenter::cutArmSpikes(int top, int bottom) {
  // An arm hanging close to the body touches the torso's run on a row here and there (a noisy depth
  // step bridged): such a row is wider than its neighbours by an arm's width. It is held to the
  // median sides of the rows round it (from before this pass, so one spike does not move the next).
  spike_first_.assign(row_first_.begin() + top, row_first_.begin() + bottom + 1);
  spike_last_.assign(row_last_.begin() + top, row_last_.begin() + bottom + 1);
  const int rows = bottom - top + 1;
  int firsts[2 * kSpikeNeighbourRows], lasts[2 * kSpikeNeighbourRows], widths[2 * kSpikeNeighbourRows];
  for (int i = kSpikeNeighbourRows; i < rows - kSpikeNeighbourRows; ++i) {
    int n = 0;
    for (int j = i - kSpikeNeighbourRows; j <= i + kSpikeNeighbourRows; ++j) {
      if (j == i) continue;
      firsts[n] = spike_first_[static_cast<std::size_t>(j)];
      lasts[n] = spike_last_[static_cast<std::size_t>(j)];
      widths[n] = lasts[n] - firsts[n] + 1;
      ++n;
    }
    const int mid = n / 2;
    std::nth_element(widths, widths + mid, widths + n);
    const int w = spike_last_[static_cast<std::size_t>(i)] - spike_first_[static_cast<std::size_t>(i)] + 1;
    if (w <= kSpikeJump * widths[mid]) continue;
    std::nth_element(firsts, firsts + mid, firsts + n);
    std::nth_element(lasts, lasts + mid, lasts + n);
    const auto v = static_cast<std::size_t>(top + i);
    row_first_[v] = std::max(row_first_[v], firsts[mid]);
    row_last_[v] = std::min(row_last_[v], lasts[mid]);
  }
}

const char* Segmenter::judgeBack(const DepthFrame& frame) {
  const Intrinsics& k = frame.intrinsics;
  const int w = frame.width();
  const float* depth = frame.depth_m.data();
  scratch_.clear();
  roundness_.clear();
  double depth_sum = 0.0;
  int rows = 0;
  for (int v = band_top_; v <= band_bottom_; ++v) {
    const double z = row_depth_m_[static_cast<std::size_t>(v)];
    const int first = row_first_[static_cast<std::size_t>(v)], last = row_last_[static_cast<std::size_t>(v)];
    if (!(z > 0.0) || last < first) continue;
    const int width_px = last - first + 1;
    scratch_.push_back(width_px * z / k.fx);
    depth_sum += z;
    ++rows;
    if (width_px < 20) continue;
    // Mean depth over [a, b] of the row's valid pixels.
    const float* drow = depth + static_cast<std::size_t>(v) * w;
    auto meanDepth = [&](int a, int b) {
      double s = 0.0;
      int c = 0;
      for (int u = a; u <= b; ++u)
        if (std::isfinite(drow[u]) && drow[u] > 0.0f) {
          s += drow[u];
          ++c;
        }
      return c > 0 ? s / c : std::numeric_limits<double>::quiet_NaN();
    };
    const int tenth = width_px / 10, mid = (first + last) / 2, half_tenth = std::max(1, width_px / 20);
    const double z_left = meanDepth(first + tenth, first + 2 * tenth);
    const double z_right = meanDepth(last - 2 * tenth, last - tenth);
    const double z_mid = meanDepth(mid - half_tenth, mid + half_tenth);
    const double bulge_m = 0.5 * (z_left + z_right) - z_mid;
    if (std::isfinite(bulge_m)) roundness_.push_back(bulge_m / (width_px * z_mid / k.fx));
  }
  if (rows == 0) return "no back found: no surface facing the camera is large enough";
  const double width_m = medianOf(scratch_);
  const double height_m = (band_bottom_ - band_top_ + 1) * (depth_sum / rows) / k.fy;
  if (width_m > config_.back_max_width_m)
    return "no back found: the nearest large surface is wider than a back (a wall, a table or the room)";
  if (width_m < config_.back_min_width_m) return "no back found: the nearest surface is narrower than a back";
  if (height_m < config_.back_min_height_m) return "no back found: the nearest surface is shorter than a back";
  if (height_m > config_.back_max_height_m) return "no back found: the nearest surface is taller than a back";
  if (config_.back_min_roundness > 0.0 && !(medianOf(roundness_) >= config_.back_min_roundness))
    return "no back found: the nearest surface is flat (a wall, a box or a seat), a back is rounded";
  return nullptr;
}

void Segmenter::runBack(const DepthFrame& frame) {
  back_reason_ = nullptr;
  band_top_ = band_bottom_ = -1;
  armpit_row_ = -1;
  markFacing(frame);
  const int chosen = chooseBackComponent(frame);  // reads last frame's mask, so it is cleared after
  std::fill(out_.mask.begin(), out_.mask.end(), std::uint8_t{0});
  if (chosen == 0) return;
  keepTorsoRows(frame, chosen);
  if (band_top_ < 0) return;
  back_reason_ = judgeBack(frame);
}

void Segmenter::rememberBack() {
  if (spec_.kind == RegionKind::BackPreset && out_.valid()) {
    previous_back_count_ = out_.pixel_count;
    previous_top_ = band_top_;
    previous_bottom_ = band_bottom_;
    previous_armpit_row_ = armpit_row_;
  } else {
    previous_back_count_ = 0;
  }
}

}  // namespace bath
