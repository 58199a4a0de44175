// The main window: the carer's three steps on the left, the live 3-D view and depth image, the state in
// plain words, Start, and the big Stop button. Split by concern: main_window.cpp (layout, menus),
// main_window_routine.cpp (the routine as a document), main_window_examples.cpp (File ▸ Open example),
// main_window_run.cpp (devices, engine, preview).
#pragma once

#include "engine/depth_frame.h"
#include "widgets/routine_document.h"

#include <QMainWindow>

#include <deque>
#include <functional>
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
class StopGuard;
class RobotSystem;
class RoutinePanel;
class ViewLayersPanel;
struct EngineSnapshot;
struct SessionSample;
struct PreviewResult;
struct Routine;
struct WashPlan;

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
  // The arm moves, or may move by itself (a fault that clears resumes): Esc and Space stop it
  // from any window then, and no window may be modal.
  bool armCanMove() const;
  // The camera is a recording that has played to its end.
  bool recordingEnded() const;
  StopGuard* stopGuard() const { return stop_guard_; }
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

  // The selected step of the wash (what the panel edits), and the whole wash.
  const RoutineDocument& routine() const { return routine_; }
  const WashDocument& wash() const { return wash_; }
  int selectedStep() const { return step_; }
  // Replaces the wash with this one routine (one step) and refreshes every view of it.
  void applyRoutine(const RoutineDocument& routine);
  // Replaces the wash (open, undo, redo), selects step `step` and refreshes every view of it.
  void applyWash(const WashDocument& wash, int step);
  const QString& routinePath() const { return routine_path_; }
  bool openRoutine(const QString& path);
  // Opens an example routine (File ▸ Open example) as a new, unsaved routine; `title` names it to the carer.
  // Opens an installed example as a new routine; false when it could not (or waits for the answer
  // about unsaved changes, and opens after it).
  bool openExample(const QString& path, const QString& title);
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
  void saveRoutine();
  // Asks where to save (non-modal); `then` runs once the routine was saved there.
  void saveRoutineAsDialog(std::function<void()> then = {});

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
  // File ▸ Open example, added to `file_menu` (main_window_examples.cpp).
  void buildExamplesMenu(QMenu* file_menu);
  void buildViewLayersDock();
  void buildDevicesMenu(QMenu* menu);
  void chooseCamera(const QString& spec);
  void chooseArm(const QString& spec);
  // Opens the current recording again from its first frame.
  void playRecordingAgain();
  void pollCamera();
  void pollEngine();
  void showPreview(const PreviewResult& preview);
  void updateCameraStatus();
  void updateStartButton();
  // The same, from a snapshot the caller already read (null: none yet).
  void updateStartButtonFor(const EngineSnapshot* newest);
  QString stateTextFor(const EngineSnapshot* newest) const;
  void setStateText(const QString& text);
  void updateTitle();
  void rememberRecent(const QString& path);
  void rebuildRecentMenu();
  // Runs `proceed` at once when nothing is unsaved; otherwise asks (non-modal) whether to save, and
  // runs it after Discard or a successful save, never after Cancel.
  void maybeSaveThen(std::function<void()> proceed);
  bool loadExample(const QString& path, const QString& title);
  void showProblem(const QString& title, const QString& text);
  // The engine's routine for the current document, or nullopt with *why (built from scratch).
  std::optional<Routine> engineRoutine(QString* why) const;
  // The same for one step of the wash.
  std::optional<Routine> engineRoutineFor(const RoutineDocument& step, QString* why) const;
  // The wash's step list: each step's line, with how far the wash got with it (from `newest`).
  void showSteps(const EngineSnapshot* newest);
  void onStepCommand(int command);  // a RoutinePanel::StepCommand
  void onStepSelected(int index);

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
  StopGuard* stop_guard_ = nullptr;
  RoutinePanel* routine_panel_ = nullptr;
  PlotsPanel* plots_ = nullptr;
  QDockWidget* plots_dock_ = nullptr;
  QDockWidget* controls_dock_ = nullptr;
  bool layout_checked_ = false;  // the first show's check that the frame fits the screen
  SessionBrowser* browser_ = nullptr;
  bool replaying_ = false;
  QUndoStack* undo_stack_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  RoutineDocument routine_;  // the selected step of wash_, as the panel edits it
  WashDocument wash_;
  int step_ = 0;             // the selected step
  QString routine_path_;
  QString start_blocker_;
  std::shared_ptr<const Routine> engine_routine_;  // engineRoutine() of the current document, kept
  QString engine_routine_problem_;                 // why there is none
  std::shared_ptr<const WashPlan> engine_plan_;    // every step's engine routine; null when one has none
  std::uint64_t last_sequence_ = 0;
  bool have_frame_ = false;
  bool preview_ok_ = false;
  double preview_length_m_ = 0.0;
  bool close_confirmed_ = false;      // the carer answered the unsaved-changes question: close
  std::uint64_t stops_at_start_ = 0;  // stop count when Start was last pressed
  std::deque<Clock::time_point> frame_times_;
  Clock::time_point last_engine_poll_{};
  Clock::time_point last_preview_{};  // when the live preview last fitted the path (at most 10 Hz)
  double fps_ = 0.0;
};

}  // namespace bath
