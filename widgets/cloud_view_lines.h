// Internal to the 3-D view (cloud_view.cpp, cloud_view_layers.cpp): its colours, sizes and the
// helpers that fill a VTK line set without allocating once warm. Not part of the widget's interface.
#pragma once

#include "engine/pose.h"
#include "widgets/cloud_view.h"

#include <QColor>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>

namespace bath::cloud_view_internal {

using Rgb = std::array<unsigned char, 3>;

// Arrow colours: tangent x red, tangent y green, normal blue (the paper's figures 3 and 4).
constexpr Rgb kRed{229, 57, 53};
constexpr Rgb kGreen{67, 160, 71};
constexpr Rgb kBlue{30, 136, 229};
// The arm's own frame: the same hues, lighter, so it reads apart from the target it follows.
constexpr Rgb kLightRed{255, 171, 171};
constexpr Rgb kLightGreen{178, 235, 180};
constexpr Rgb kLightBlue{150, 210, 255};
constexpr Rgb kCyan{0, 229, 255};
constexpr Rgb kPathRed{255, 23, 68};
constexpr Rgb kViolet{206, 70, 255};  // apart from the warm colours of a near body
constexpr Rgb kBoxWhite{240, 240, 240};
constexpr Rgb kFrustumGrey{150, 164, 172};
constexpr Rgb kBackground{36, 39, 45};  // between the two background gradient colours
constexpr Rgb kContactYellow{255, 213, 79};  // where the sponge touches (the depth image's region box colour)

constexpr std::size_t kTrailCapacity = 512;  // about 17 s at the 30 Hz display rate
constexpr double kMaxTrail_s = 15.0;
constexpr double kFrustumNear_m = 0.5;
constexpr int kLegendRow_px = 17;
constexpr int kLegendPad_px = 6;

// Empties a line set without giving its memory back, so refilling it each frame does not allocate.
inline void resetLines(vtkPolyData* data) {
  data->GetPoints()->Reset();
  data->GetLines()->Reset();
  vtkUnsignedCharArray::SafeDownCast(data->GetCellData()->GetScalars())->Reset();
}

inline void addSegment(vtkPolyData* data, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgb& rgb) {
  vtkPoints* pts = data->GetPoints();
  const vtkIdType ids[2] = {pts->InsertNextPoint(a.data()), pts->InsertNextPoint(b.data())};
  data->GetLines()->InsertNextCell(2, ids);
  vtkUnsignedCharArray::SafeDownCast(data->GetCellData()->GetScalars())->InsertNextTypedTuple(rgb.data());
}

inline void finishLines(vtkPolyData* data) {
  data->GetPoints()->Modified();
  data->GetLines()->Modified();
  data->GetCellData()->GetScalars()->Modified();
  data->Modified();
}

// Three arrows at a pose: x (red), y (green) and the normal -z (blue), `length_m` long.
inline Eigen::Vector3d lifted(const Pose& pose) {
  return pose.position - CloudView::kArrowLift_m * pose.orientation.toRotationMatrix().col(2);
}

inline void addFrame(vtkPolyData* data, const Pose& pose, double length_m, const std::array<Rgb, 3>& colours) {
  const Eigen::Matrix3d r = pose.rotation();
  const Eigen::Vector3d o = lifted(pose);
  addSegment(data, o, o + length_m * r.col(0), colours[0]);
  addSegment(data, o, o + length_m * r.col(1), colours[1]);
  addSegment(data, o, o - length_m * r.col(2), colours[2]);
}

inline QColor toQColor(const Rgb& c) { return QColor(c[0], c[1], c[2]); }

inline bool samePose(const std::optional<Pose>& a, const std::optional<Pose>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->position == b->position && a->orientation.coeffs() == b->orientation.coeffs());
}

}  // namespace bath::cloud_view_internal
