// Experiment 3 of the paper: a person seated on a stool with their back to the camera, breathing
// (a few mm at about 0.25 Hz) and swaying slowly, so the surface moves and deforms.
#pragma once

#include "devices/sim_scene.h"

#include <memory>
#include <string>

namespace bath {

class BackScene final : public SimScene {
 public:
  // Loads a standing body mesh (metres, y up, facing +z, feet at y = 0, as the SMPL-derived mesh
  // in shared/data/meshes) and bends it into a seated pose. Null and *error on a bad mesh file.
  static std::unique_ptr<BackScene> load(const std::string& mesh_path, std::string* error);
  // The default body mesh: kDefaultMeshFile in $BATH_MESH_DIR when set, else in the meshes folder of
  // the installed data (dataDir() in devices/data_dir.h: $BATH_DATA_DIR or ../share/bathassist from
  // the executable). Only one place is tried, so a wrong setting is reported rather than masked.
  static std::string defaultMeshPath();
  static constexpr const char* kDefaultMeshFile = "odedstein_human_man.obj";

  std::string description() const override { return "simulated seated person, back to the camera"; }
  void render(double t_s, DepthRenderer& renderer, FrameTruth* truth) const override;

  // Breathing displacement of the back at time t_s, metres (positive = expanded).
  static double breathingOffset_m(double t_s);

  static constexpr double kBreathingAmplitude_m = 0.004;
  static constexpr double kBreathingRate_hz = 0.25;
  static constexpr double kBackDistance_m = 1.0;  // camera to the middle of the back

 private:
  BackScene(TriangleMesh seated, const TriangleMesh& stool);

  TriangleMesh seated_;                 // body in the seated pose, body frame (y up, facing +z)
  std::vector<float> torso_weight_;     // how much each vertex breathes
  std::vector<float> upper_weight_;     // how much each vertex follows the sway
  std::vector<Eigen::Vector2f> radial_;  // breathing direction in the x-z plane
  TriangleMesh stool_;
  TriangleMesh wall_;
  mutable TriangleMesh posed_;          // scratch for the per-frame pose
};

}  // namespace bath
