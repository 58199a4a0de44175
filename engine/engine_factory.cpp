#include "engine/engine_factory.h"

#include "engine/constant_speed_motion.h"
#include "engine/fitter_mapper.h"
#include "engine/planner_motion.h"
#include "engine/window_pca_mapper.h"

namespace bath {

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
    mapper = std::make_unique<FitterMapper>(c);
  }
  MotionFactory motion;
  if (options.motion == MotionKind::ConstantSpeed) {
    motion = [](const Routine& r) -> std::unique_ptr<MotionSource> { return std::make_unique<ConstantSpeedMotion>(r); };
  } else {
    motion = [](const Routine& r) -> std::unique_ptr<MotionSource> { return std::make_unique<PlannerMotion>(r); };
  }
  return std::make_unique<Engine>(config, std::move(frames), std::move(mapper), arm, std::move(motion));
}

}  // namespace bath
