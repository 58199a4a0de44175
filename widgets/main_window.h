// The main window: the carer's three steps on the left, the live 3-D view and depth image, the state in
// plain words, Start, and the big Stop button. Split by concern: main_window.cpp (layout, menus),
// main_window_routine.cpp (the routine as a document), main_window_run.cpp (devices, engine, preview).
#pragma once

#include "engine/depth_frame.h"
#include "widgets/routine_document.h"

#include <QMainWindow>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTimer;
class QUndoStack;

namespace bath {

class CloudView;
class DepthImageView;
class LivePreview;
class PlotsPanel;
class SessionBrowser;
class RobotSystem;
class RoutinePanel;
class ViewLayersPanel;
struct EngineSnapshot;
struct SessionSample;
struct PreviewResult;
struct Routine;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(RobotSystem& system, QWidget* parent = nullptr);
  ~MainWindow() override;

  CloudView* cloudView() const { return cloud_view_; }
  DepthImageView* depthView() const { return depth_view_; }
  QPushButton* stopButton() const { return stop_button_; }
  QPushButton* startButton() const { return start_button_; }
  RoutinePanel* routinePanel() const { return routine_panel_; }
  // The researcher's 3-D view layers (View menu), hidden by default.
  QDockWidget* viewLayersDock() const { return layers_dock_; }
  ViewLayersPanel* viewLayersPanel() const { return layers_panel_; }
  QUndoStack* undoStack() const { return undo_stack_; }
  double framesPerSecond() const { return fps_; }
  RobotSystem& system() { return system_; }
  // Why Start is not possible now, in plain words; empty when it is.
  QString startBlocker() const { return start_blocker_; }
  QString stateText() const;
  PlotsPanel* plotsPanel() const { return plots_; }
  QDockWidget* plotsDock() const { return plots_dock_; }
  // The bottom bar (state, progress, Start, STOP): a fixed dock across the whole width, below the
  // side docks, so STOP stays in the bottom-right corner whichever docks are open.
  QDockWidget* controlsDock() const { return controls_dock_; }
  // Shows exactly the docks named ("plots", "layers"; others are ignored), hiding the rest.
  void showDocks(const QStringList& names);
  // The width of the carer's three steps on the left, the same in every language.
  static constexpr int kLeftPanelWidth_px = 360;
  // The session browser (File ▸ Sessions…), created and refreshed on demand; shown when `show`.
  SessionBrowser* openSessionBrowser(bool show = true);
  // Showing a recorded session in the plots and the 3-D view (the engine and arm are not involved).
  bool replaying() const { return replaying_; }

  const RoutineDocument& routine() const { return routine_; }
  // Replaces the routine (open, undo, redo) and refreshes every view of it.
  void applyRoutine(const RoutineDocument& routine);
  const QString& routinePath() const { return routine_path_; }
  bool openRoutine(const QString& path);
  bool saveRoutineAs(const QString& path);

 public slots:
  void stopEverything();
  void startRoutine();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private slots:
  void tick();
  void onRoutineEdited(const RoutineDocument& routine, const QString& what);
  void onDrawingFinished(const QVector<QPointF>& points, const QVector<double>& times_s);
  void onRegionBoxDrawn(const QRect& box);
  void newRoutine();
  void openRoutineDialog();
  bool saveRoutine();
  bool saveRoutineAsDialog();

 private:
  void buildUi();
  void buildPlotsDock();
  // The bottom bar's widgets in controls_dock_ (rebuilt with the texts on a language change).
  void buildControls();
  // The side docks share the right edge as tabs, so opening one never widens the window.
  void arrangeSideDocks();
  // Window geometry (maximised too) and the docks' arrangement, from and to the settings.
  void restoreLayout();
  void saveLayout() const;
  // First start (nothing saved): as large as the screen's free area allows, frame included.
  void fitToScreen();
  // Begins recording a session for the routine being started (a status-bar line when it cannot).
  void beginSession();
  void onReplay(const QString& title, const std::vector<SessionSample>& samples);
  void buildMenus();
  void buildViewLayersDock();
  void buildDevicesMenu(QMenu* menu);
  void chooseCamera(const QString& spec);
  void chooseArm(const QString& spec);
  void pollCamera();
  void pollEngine();
  void showPreview(const PreviewResult& preview);
  void updateCameraStatus();
  void updateStartButton();
  // The same, from a snapshot the caller already read (null: none yet).
  void updateStartButtonFor(const EngineSnapshot* newest);
  QString stateTextFor(const EngineSnapshot* newest) const;
  void updateTitle();
  void rememberRecent(const QString& path);
  void rebuildRecentMenu();
  // Asks whether to save unsaved changes; false when the carer cancels.
  bool maybeSave();
  void showProblem(const QString& title, const QString& text);
  // The engine's routine for the current document, or nullopt with *why (built from scratch).
  std::optional<Routine> engineRoutine(QString* why) const;

  RobotSystem& system_;
  std::unique_ptr<LivePreview> preview_;
  CloudView* cloud_view_ = nullptr;
  QDockWidget* layers_dock_ = nullptr;
  ViewLayersPanel* layers_panel_ = nullptr;
  DepthImageView* depth_view_ = nullptr;
  QPushButton* stop_button_ = nullptr;
  QPushButton* start_button_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* state_label_ = nullptr;
  QLabel* start_hint_ = nullptr;
  QLabel* camera_label_ = nullptr;
  QLabel* arm_label_ = nullptr;
  QTimer* render_timer_ = nullptr;
  RoutinePanel* routine_panel_ = nullptr;
  PlotsPanel* plots_ = nullptr;
  QDockWidget* plots_dock_ = nullptr;
  QDockWidget* controls_dock_ = nullptr;
  bool layout_checked_ = false;  // the first show's check that the frame fits the screen
  SessionBrowser* browser_ = nullptr;
  bool replaying_ = false;
  QUndoStack* undo_stack_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  RoutineDocument routine_;
  QString routine_path_;
  QString start_blocker_;
  std::shared_ptr<const Routine> engine_routine_;  // engineRoutine() of the current document, kept
  QString engine_routine_problem_;                 // why there is none
  std::uint64_t last_sequence_ = 0;
  bool have_frame_ = false;
  bool preview_ok_ = false;
  double preview_length_m_ = 0.0;
  std::uint64_t stops_at_start_ = 0;  // stop count when Start was last pressed
  std::deque<Clock::time_point> frame_times_;
  double fps_ = 0.0;
};

}  // namespace bath
