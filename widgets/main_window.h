// The main window: 3-D view and depth image of the live camera, status, and the big Stop button.
#pragma once

#include "devices/camera.h"
#include "engine/engine.h"

#include "widgets/routine_document.h"

#include <QMainWindow>

#include <deque>
#include <memory>

class QLabel;
class QMenu;
class QPushButton;
class QTimer;
class QUndoStack;

namespace bath {

class CloudView;
class DepthImageView;
class RoutinePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow(Engine& engine, std::unique_ptr<Camera> camera, QWidget* parent = nullptr);
  ~MainWindow() override;

  CloudView* cloudView() const { return cloud_view_; }
  DepthImageView* depthView() const { return depth_view_; }
  QPushButton* stopButton() const { return stop_button_; }
  RoutinePanel* routinePanel() const { return routine_panel_; }
  QUndoStack* undoStack() const { return undo_stack_; }
  double framesPerSecond() const { return fps_; }

  const RoutineDocument& routine() const { return routine_; }
  // Replaces the routine (open, undo, redo) and refreshes every view of it.
  void applyRoutine(const RoutineDocument& routine);
  const QString& routinePath() const { return routine_path_; }
  bool openRoutine(const QString& path);
  bool saveRoutineAs(const QString& path);

 public slots:
  void stopEverything();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;

 private slots:
  void pollCamera();
  void onRoutineEdited(const RoutineDocument& routine, const QString& what);
  void onDrawingFinished(const QVector<QPointF>& points, const QVector<double>& times_s);
  void newRoutine();
  void openRoutineDialog();
  bool saveRoutine();
  bool saveRoutineAsDialog();

 private:
  void buildUi();
  void buildMenus();
  void updateCameraStatus();
  void updateTitle();
  void rememberRecent(const QString& path);
  void rebuildRecentMenu();
  // Asks whether to save unsaved changes; false when the carer cancels.
  bool maybeSave();
  void showProblem(const QString& title, const QString& text);

  Engine& engine_;
  std::unique_ptr<Camera> camera_;
  CloudView* cloud_view_ = nullptr;
  DepthImageView* depth_view_ = nullptr;
  QPushButton* stop_button_ = nullptr;
  QLabel* state_label_ = nullptr;
  QLabel* camera_label_ = nullptr;
  RoutinePanel* routine_panel_ = nullptr;
  QUndoStack* undo_stack_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  RoutineDocument routine_;
  QString routine_path_;
  QTimer* render_timer_ = nullptr;
  std::uint64_t last_sequence_ = 0;
  bool have_frame_ = false;
  std::deque<Clock::time_point> frame_times_;
  double fps_ = 0.0;
};

}  // namespace bath
