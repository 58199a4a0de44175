// Where the programs find their data (devices/data_dir.h): beside the executable, or $BATH_DATA_DIR.
#include "devices/back_scene.h"
#include "devices/camera.h"
#include "devices/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace {

// Sets an environment variable for one test and puts the old value back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST(DataDir, is_share_bathassist_beside_the_executables_folder) {
  ScopedEnv data("BATH_DATA_DIR", nullptr);
  const std::filesystem::path exe_dir = bath::executableDir();
  ASSERT_FALSE(exe_dir.empty());
  EXPECT_TRUE(std::filesystem::exists(exe_dir / "bath_unit_tests")) << exe_dir;
  EXPECT_EQ(bath::dataDir(), (exe_dir.parent_path() / "share" / "bathassist").lexically_normal());
}

TEST(DataDir, the_build_tree_has_the_body_mesh_and_the_examples_staged_like_an_installation) {
  ScopedEnv data("BATH_DATA_DIR", nullptr);
  ScopedEnv mesh("BATH_MESH_DIR", nullptr);
  EXPECT_EQ(std::filesystem::path(bath::BackScene::defaultMeshPath()),
            bath::dataDir() / "meshes" / bath::BackScene::kDefaultMeshFile);
  EXPECT_TRUE(std::filesystem::exists(bath::BackScene::defaultMeshPath()));
  EXPECT_TRUE(std::filesystem::exists(bath::dataDir() / "meshes" / "odedstein_human_man.obj.license"));
  EXPECT_TRUE(std::filesystem::exists(bath::dataDir() / "examples" / "back-waves.bathroutine"));
}

TEST(DataDir, bath_data_dir_overrides_the_folder_and_sim_back_names_the_missing_mesh) {
  ScopedEnv mesh("BATH_MESH_DIR", nullptr);
  ScopedEnv data("BATH_DATA_DIR", "/nonexistent/bathassist-data");
  EXPECT_EQ(bath::dataDir(), std::filesystem::path("/nonexistent/bathassist-data"));
  EXPECT_EQ(bath::BackScene::defaultMeshPath(), "/nonexistent/bathassist-data/meshes/odedstein_human_man.obj");
  std::string error;
  EXPECT_FALSE(bath::makeCamera("sim:back", &error));
  EXPECT_NE(error.find("no body mesh at /nonexistent/bathassist-data/meshes/odedstein_human_man.obj"), std::string::npos)
      << error;
}

TEST(DataDir, bath_mesh_dir_still_picks_the_mesh_folder_alone) {
  ScopedEnv data("BATH_DATA_DIR", "/nonexistent/bathassist-data");
  ScopedEnv mesh("BATH_MESH_DIR", "/elsewhere/meshes");
  EXPECT_EQ(bath::BackScene::defaultMeshPath(), "/elsewhere/meshes/odedstein_human_man.obj");
}
