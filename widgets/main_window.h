// The main window: 3-D view and depth image of the live camera, status, and the big Stop button.
#pragma once

#include "devices/camera.h"
#include "engine/engine.h"

#include <QMainWindow>

#include <deque>
#include <memory>

class QLabel;
class QPushButton;
class QTimer;

namespace bath {

class CloudView;
class DepthImageView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow(Engine& engine, std::unique_ptr<Camera> camera, QWidget* parent = nullptr);
  ~MainWindow() override;

  CloudView* cloudView() const { return cloud_view_; }
  DepthImageView* depthView() const { return depth_view_; }
  QPushButton* stopButton() const { return stop_button_; }
  double framesPerSecond() const { return fps_; }

 public slots:
  void stopEverything();

 private slots:
  void pollCamera();

 private:
  void buildMenus();
  void updateCameraStatus();

  Engine& engine_;
  std::unique_ptr<Camera> camera_;
  CloudView* cloud_view_ = nullptr;
  DepthImageView* depth_view_ = nullptr;
  QPushButton* stop_button_ = nullptr;
  QLabel* state_label_ = nullptr;
  QLabel* camera_label_ = nullptr;
  QTimer* render_timer_ = nullptr;
  std::uint64_t last_sequence_ = 0;
  bool have_frame_ = false;
  std::deque<Clock::time_point> frame_times_;
  double fps_ = 0.0;
};

}  // namespace bath
