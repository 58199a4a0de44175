#include "engine/engine_factory.h"

#include "engine/constant_speed_motion.h"
#include "engine/fitter_mapper.h"
#include "engine/planner_motion.h"
#include "engine/window_pca_mapper.h"

namespace bath {
namespace {

constexpr double kMethodTargetSmoothing_s = 0.1;
constexpr int kMethodPreviewPoints = 96;

// A motion source whose tool heading is the canonical x axis (ToolHeading::RegionAxis); the rest
// of the plan is the wrapped source's.
class RegionAxisHeading final : public MotionSource {
 public:
  explicit RegionAxisHeading(std::unique_ptr<MotionSource> inner) : inner_(std::move(inner)) {}
  void reset() override { inner_->reset(); }
  MotionSample step(const MotionStepInput& input) override { return fixed(inner_->step(input)); }
  void hold() override { inner_->hold(); }
  MotionSample current() const override { return fixed(inner_->current()); }
  std::vector<Eigen::Vector2d> preview(int max_points) const override { return inner_->preview(max_points); }
  std::string avoidUnmappable(const std::vector<Eigen::Vector2d>& points, const std::vector<bool>& mappable,
                              double metres_per_unit) override {
    return inner_->avoidUnmappable(points, mappable, metres_per_unit);
  }

 private:
  static MotionSample fixed(MotionSample sample) {
    sample.tangent = Eigen::Vector2d::UnitX();
    return sample;
  }
  std::unique_ptr<MotionSource> inner_;
};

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
    c.fitter.rotation = options.map_rotation;
    c.fitter.face_plane_map = options.face_plane_map;
    mapper = std::make_unique<FitterMapper>(c);
  }
  MotionFactory motion;
  if (options.motion == MotionKind::ConstantSpeed) {
    motion = [](const Routine& r) -> std::unique_ptr<MotionSource> { return std::make_unique<ConstantSpeedMotion>(r); };
  } else {
    motion = [](const Routine& r) -> std::unique_ptr<MotionSource> { return std::make_unique<PlannerMotion>(r); };
  }
  if (options.heading == ToolHeading::RegionAxis)
    motion = [inner = std::move(motion)](const Routine& r) -> std::unique_ptr<MotionSource> {
      return std::make_unique<RegionAxisHeading>(inner(r));
    };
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
