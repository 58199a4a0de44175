// Experiment 3 of the paper: a person seated on a stool with their back to the camera, breathing
// (a few mm at about 0.25 Hz) and swaying slowly, so the surface moves and deforms. The same person
// can hold the arms out to be washed (sim:arms); every pixel of the body carries its part's label.
#pragma once

#include "devices/sim_scene.h"

#include <cstdint>
#include <memory>
#include <string>

namespace bath {

// How the seated person holds the arms.
enum class SeatedPose {
  ArmsDown,    // beside the body (sim:back, experiment 3)
  ArmsRaised,  // raised sideways 70° and 25° forward, elbows bent 40°, apart from the torso (sim:arms)
  // Arms down as sim:back, seen from in front and above (a carer's eye) so the lower legs show
  // (sim:legs): the person's left is the image's right.
  LegsFromFront,
};

class BackScene final : public SimScene {
 public:
  // Loads a standing body mesh (metres, y up, facing +z, feet at y = 0, arms out in a T, as the
  // SMPL-derived mesh in shared/data/meshes) and bends it into a seated pose. Null and *error on a
  // bad mesh file.
  static std::unique_ptr<BackScene> load(const std::string& mesh_path, std::string* error,
                                         SeatedPose pose = SeatedPose::ArmsDown);
  // The default body mesh: kDefaultMeshFile in $BATH_MESH_DIR when set, else in the meshes folder of
  // the installed data (dataDir() in devices/data_dir.h: $BATH_DATA_DIR or ../share/bathassist from
  // the executable). Only one place is tried, so a wrong setting is reported rather than masked.
  static std::string defaultMeshPath();
  static constexpr const char* kDefaultMeshFile = "odedstein_human_man.obj";

  std::string description() const override {
    switch (pose_) {
      case SeatedPose::ArmsDown: return "simulated seated person, back to the camera";
      case SeatedPose::ArmsRaised: return "simulated seated person, back to the camera, arms held out";
      case SeatedPose::LegsFromFront: return "simulated seated person seen from in front and above, lower legs in view";
    }
    return "simulated seated person";
  }
  void render(double t_s, DepthRenderer& renderer, FrameTruth* truth) const override;

  // Breathing displacement of the back at time t_s, metres (positive = expanded).
  static double breathingOffset_m(double t_s);

  static constexpr double kBreathingAmplitude_m = 0.004;
  static constexpr double kBreathingRate_hz = 0.25;
  static constexpr double kBackDistance_m = 1.0;  // camera to the middle of the back
  // With the arms held out the camera stands farther back, so both hands stay in the picture.
  static constexpr double kArmsBackDistance_m = 1.35;
  // sim:legs: the camera 1.6 m in front of the person at 1.5 m height, looking 28° down.
  static constexpr double kLegsCameraAhead_m = 1.6, kLegsCameraHeight_m = 1.5, kLegsCameraPitch_deg = 28.0;

  // The BodyPart (engine/body_part.h) of each triangle of the posed body.
  const std::vector<std::uint8_t>& triangleParts() const { return triangle_parts_; }

 private:
  BackScene(TriangleMesh seated, const TriangleMesh& stool, SeatedPose pose);

  SeatedPose pose_;
  std::vector<std::uint8_t> triangle_parts_;
  TriangleMesh seated_;                 // body in the seated pose, body frame (y up, facing +z)
  std::vector<float> torso_weight_;     // how much each vertex breathes
  std::vector<float> upper_weight_;     // how much each vertex follows the sway
  std::vector<Eigen::Vector2f> radial_;  // breathing direction in the x-z plane
  TriangleMesh stool_;
  TriangleMesh wall_;
  mutable TriangleMesh posed_;          // scratch for the per-frame pose
};

}  // namespace bath
