#include "engine/engine_factory.h"

#include "engine/constant_speed_motion.h"
#include "engine/fitter_mapper.h"
#include "engine/planner_motion.h"
#include "engine/window_pca_mapper.h"

namespace bath {
namespace {

constexpr double kMethodTargetSmoothing_s = 0.1;
constexpr int kMethodPreviewPoints = 96;

}  // namespace

std::unique_ptr<Engine> makeMethodEngine(EngineConfig config, FrameSource frames, Arm* arm,
                                         const MethodEngineOptions& options) {
  std::unique_ptr<SurfaceMapper> mapper;
  if (options.mapper == MapperKind::WindowPca) {
    WindowPcaMapperConfig c;
    c.camera_to_base = options.camera_to_base;
    mapper = std::make_unique<WindowPcaMapper>(c);
  } else {
    FitterMapperConfig c;
    c.camera_to_base = options.camera_to_base;
    c.defer_segmentation = true;  // the engine calls finishFrame() after the command
    mapper = std::make_unique<FitterMapper>(c);
  }
  MotionFactory motion;
  if (options.motion == MotionKind::ConstantSpeed) {
    motion = [](const Routine& r) -> std::unique_ptr<MotionSource> { return std::make_unique<ConstantSpeedMotion>(r); };
  } else {
    motion = [](const Routine& r) -> std::unique_ptr<MotionSource> { return std::make_unique<PlannerMotion>(r); };
  }
  // The fitter's normals wobble by a few degrees frame to frame on a curved back; at a 0.2 m
  // stand-off that is a centimetre a cycle unless the target is smoothed.
  config.camera_to_base = options.camera_to_base;
  if (config.target_smoothing_s <= 0.0) config.target_smoothing_s = kMethodTargetSmoothing_s;
  // The preview also tells the planner which stretches ahead the camera cannot see: twice the
  // default density, mapped after the command over a few cycles.
  if (config.preview_points == EngineConfig{}.preview_points) config.preview_points = kMethodPreviewPoints;
  return std::make_unique<Engine>(config, std::move(frames), std::move(mapper), arm, std::move(motion));
}

}  // namespace bath
