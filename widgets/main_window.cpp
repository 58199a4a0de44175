#include "widgets/main_window.h"

#include "widgets/cloud_view.h"
#include "widgets/depth_image_view.h"
#include "widgets/dialogs.h"
#include "widgets/language.h"
#include "widgets/live_preview.h"
#include "widgets/plots_panel.h"
#include "widgets/session_browser.h"
#include "widgets/stop_guard.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"
#include "widgets/view_layers_panel.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QSettings>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScreen>
#include <QShortcut>
#include <QShowEvent>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

namespace bath {
namespace {
// The camera is polled three times per 30 Hz frame, so every frame is picked up within a few
// milliseconds even when a tick comes late; the engine's state, labels and charts at ~30 Hz.
constexpr int kCameraPollPeriod_ms = 11;
constexpr int kControlsHeight_px = 104;  // the bottom bar: two lines of state and the progress, or STOP
}

MainWindow::MainWindow(RobotSystem& system, QWidget* parent)
    : QMainWindow(parent), system_(system), preview_(std::make_unique<LivePreview>()) {
  setWindowIcon(QIcon(QStringLiteral(":/icons/bathassist.svg")));
  undo_stack_ = new QUndoStack(this);
  connect(undo_stack_, &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  // The plan for RViz2 when it was asked for last time (Devices menu).
  if (QSettings().value(QLatin1String(kPublishPlanSetting), false).toBool()) system_.setPublishPlan(true, nullptr);
  buildPlotsDock();
  buildUi();
  // Before anything else can open a window: Stop from every window, focus and menu.
  stop_guard_ = new StopGuard([this] { return armCanMove(); }, [this] { stopEverything(); }, stop_button_, this);

  // Space and Esc in the main window are Stop. While the arm can move the stop guard takes them in
  // every window; while it cannot, a dialog's Esc closes the dialog and Space types a space.
  for (const QKeySequence& key : {QKeySequence(Qt::Key_Space), QKeySequence(Qt::Key_Escape)}) {
    auto* shortcut = new QShortcut(key, this);
    shortcut->setContext(Qt::WindowShortcut);
    connect(shortcut, &QShortcut::activated, this, &MainWindow::stopEverything);
  }

  render_timer_ = new QTimer(this);
  render_timer_->setInterval(kCameraPollPeriod_ms);
  render_timer_->setTimerType(Qt::PreciseTimer);
  connect(render_timer_, &QTimer::timeout, this, &MainWindow::tick);
  render_timer_->start();

  applyWash(wash_, step_);
  undo_stack_->setClean();
  updateTitle();
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks | QMainWindow::ForceTabbedDocks);
  setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
  restoreLayout();
  if (!system_.devicesProblem().empty())
    statusBar()->showMessage(QString::fromStdString(system_.devicesProblem()), 15000);
  else if (!system_.sessionsProblem().empty())
    statusBar()->showMessage(tr("Runs are not recorded: %1").arg(QString::fromStdString(system_.sessionsProblem())), 15000);
}

void MainWindow::buildPlotsDock() {
  plots_dock_ = new QDockWidget(this);
  plots_dock_->setObjectName(QStringLiteral("plotsDock"));
  plots_ = new PlotsPanel(plots_dock_);
  plots_dock_->setWidget(plots_);
  addDockWidget(Qt::RightDockWidgetArea, plots_dock_);
  // Hidden by default; the researcher's choice is remembered.
  plots_dock_->setVisible(QSettings().value(QStringLiteral("view/plots_visible"), false).toBool());
  connect(plots_dock_->toggleViewAction(), &QAction::toggled, this,
          [](bool on) { QSettings().setValue(QStringLiteral("view/plots_visible"), on); });
  connect(plots_, &PlotsPanel::replayingChanged, this, [this](bool on) {
    replaying_ = on;
    if (!on) cloud_view_->setTargetPose(std::nullopt);
  });
  connect(plots_, &PlotsPanel::replayPose, this,
          [this](const std::optional<Pose>& reference, const std::optional<Pose>& executed) {
            if (replaying_) cloud_view_->setTargetPose(reference ? reference : executed);
          });
}

SessionBrowser* MainWindow::openSessionBrowser(bool show) {
  if (!browser_) {
    const QString db = QString::fromStdString(system_.recorder().recording() ? system_.recorder().storePath()
                                                                             : defaultSessionDbPath());
    browser_ = new SessionBrowser(db, this);
    connect(browser_, &SessionBrowser::replayRequested, this, &MainWindow::onReplay);
    browser_->setActiveSessionSource([this] { return system_.recorder().activeSession(); });
  }
  browser_->refresh(system_.recorder().activeSession());
  if (show) {
    browser_->show();
    browser_->raise();
  }
  return browser_;
}

MainWindow::~MainWindow() {
  system_.engine().stop();
  // The undo stack is a child: QObject deletes it after this destructor, and clearing it emits
  // cleanChanged into updateTitle() of a window that is no longer a MainWindow (UBSan).
  undo_stack_->disconnect(this);
}

void MainWindow::buildUi() {
  auto* central = new QWidget(this);
  auto* outer = new QVBoxLayout(central);
  outer->setContentsMargins(8, 4, 8, 0);

  auto* splitter = new QSplitter(Qt::Horizontal, central);
  auto* scroll = new QScrollArea(splitter);
  scroll->setObjectName(QStringLiteral("routineScroll"));
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  routine_panel_ = new RoutinePanel(scroll);
  scroll->setWidget(routine_panel_);
  // One width in every language (the texts wrap inside it), so the views keep their room.
  scroll->setFixedWidth(kLeftPanelWidth_px);
  splitter->addWidget(scroll);
  connect(routine_panel_, &RoutinePanel::routineEdited, this, &MainWindow::onRoutineEdited);
  connect(routine_panel_, &RoutinePanel::drawingFinished, this, &MainWindow::onDrawingFinished);
  connect(routine_panel_, &RoutinePanel::stepSelected, this, &MainWindow::onStepSelected);
  connect(routine_panel_, &RoutinePanel::stepCommand, this,
          [this](RoutinePanel::StepCommand c) { onStepCommand(static_cast<int>(c)); });
  cloud_view_ = new CloudView(splitter);
  cloud_view_->setAccessibleName(tr("3-D view of the camera"));
  depth_view_ = new DepthImageView(splitter);
  connect(depth_view_, &DepthImageView::regionBoxDrawn, this, &MainWindow::onRegionBoxDrawn);
  splitter->addWidget(cloud_view_);
  splitter->addWidget(depth_view_);
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 3);
  splitter->setStretchFactor(2, 2);
  splitter->setSizes({kLeftPanelWidth_px, 520, 360});
  splitter->setChildrenCollapsible(false);
  outer->addWidget(splitter, 1);
  setCentralWidget(central);
  buildControls();

  arm_label_ = new QLabel(this);
  arm_label_->setContentsMargins(0, 0, 16, 0);
  arm_label_->setObjectName(QStringLiteral("armLabel"));
  statusBar()->addPermanentWidget(arm_label_);
  camera_label_ = new QLabel(this);
  camera_label_->setObjectName(QStringLiteral("cameraLabel"));
  // A recorded sequence is named by its folder, which can be long: the status bar must not widen the
  // window past the screen (the text is cut at the right instead).
  arm_label_->setMaximumWidth(420);
  camera_label_->setMaximumWidth(640);
  statusBar()->addPermanentWidget(camera_label_);
  buildViewLayersDock();
  arrangeSideDocks();
  buildMenus();
  state_label_->setText(stateText());
}

void MainWindow::buildControls() {
  // The bottom bar: the state in plain words and the progress, Start, and STOP — the largest control,
  // always in the same place. It is a dock without a title that cannot be moved or closed: the bottom
  // dock area owns both bottom corners, so the bar runs under the side docks and STOP never moves.
  controls_dock_ = new QDockWidget(this);
  controls_dock_->setObjectName(QStringLiteral("controlsDock"));
  controls_dock_->setFeatures(QDockWidget::NoDockWidgetFeatures);
  controls_dock_->setAllowedAreas(Qt::BottomDockWidgetArea);
  controls_dock_->setTitleBarWidget(new QWidget(controls_dock_));
  controls_dock_->toggleViewAction()->setVisible(false);  // not offered in the docks' context menu
  auto* panel = new QWidget(controls_dock_);
  panel->setObjectName(QStringLiteral("controlsBar"));
  auto* bar = new QHBoxLayout(panel);
  bar->setContentsMargins(8, 4, 8, 4);
  auto* state_column = new QVBoxLayout();
  state_label_ = new QLabel(panel);
  state_label_->setObjectName(QStringLiteral("stateLabel"));
  state_label_->setStyleSheet(QStringLiteral("font-size: 15pt; font-weight: bold;"));
  state_label_->setWordWrap(true);
  state_column->addWidget(state_label_);
  auto* progress_row = new QHBoxLayout();
  progress_ = new QProgressBar(panel);
  progress_->setObjectName(QStringLiteral("routineProgress"));
  progress_->setRange(0, 100);
  progress_->setFormat(tr("%p% washed"));
  progress_->setMinimumWidth(300);  // room for "64 % washed · 36 % left out" in every language
  progress_row->addWidget(progress_);
  start_hint_ = new QLabel(panel);
  start_hint_->setObjectName(QStringLiteral("startHint"));
  start_hint_->setTextFormat(Qt::RichText);
  connect(start_hint_, &QLabel::linkActivated, this, [this](const QString& link) {
    if (link == QLatin1String("replay")) playRecordingAgain();
  });
  start_hint_->setWordWrap(true);
  progress_row->addWidget(start_hint_, 1);
  state_column->addLayout(progress_row);
  bar->addLayout(state_column, 1);

  start_button_ = new QPushButton(tr("Start"), panel);
  start_button_->setObjectName(QStringLiteral("startButton"));
  start_button_->setAccessibleName(tr("Start washing"));
  start_button_->setMinimumSize(150, 64);
  start_button_->setStyleSheet(QStringLiteral(
      "QPushButton { background: #2e7d32; color: white; font-size: 18pt; font-weight: bold;"
      " border-radius: 10px; padding: 6px 20px; }"
      "QPushButton:disabled { background: #a5a5a5; color: #eeeeee; }"
      "QPushButton:focus { border: 4px solid #ffd54f; }"));
  start_button_->setEnabled(false);  // until the first check says the routine can run
  connect(start_button_, &QPushButton::clicked, this, &MainWindow::startRoutine);
  bar->addWidget(start_button_);
  bar->addSpacing(24);

  stop_button_ = new QPushButton(tr("STOP"), panel);
  stop_button_->setObjectName(QStringLiteral("stopButton"));
  stop_button_->setAccessibleName(tr("Stop the arm"));
  stop_button_->setToolTip(tr("Stops the arm at once (Space or Esc)"));
  stop_button_->setMinimumSize(260, 76);
  stop_button_->setFocusPolicy(Qt::StrongFocus);
  stop_button_->setStyleSheet(QStringLiteral(
      "QPushButton { background: #c62828; color: white; font-size: 24pt; font-weight: bold;"
      " border-radius: 10px; padding: 8px 28px; }"
      "QPushButton:focus { border: 4px solid #ffd54f; }"
      "QPushButton:pressed { background: #8e0000; }"));
  // On the press, not the release: the arm stops while the finger is still coming down.
  connect(stop_button_, &QPushButton::pressed, this, &MainWindow::stopEverything);
  bar->addWidget(stop_button_);
  // One height whatever the state says (up to two lines of it), so STOP never moves when it wraps.
  panel->setFixedHeight(kControlsHeight_px);
  controls_dock_->setWidget(panel);
  addDockWidget(Qt::BottomDockWidgetArea, controls_dock_);
}

void MainWindow::arrangeSideDocks() {
  // Only the right edge: a dock on each side would need the width of both.
  for (QDockWidget* dock : {plots_dock_, layers_dock_}) dock->setAllowedAreas(Qt::RightDockWidgetArea);
  if (!plots_dock_->isFloating() && !layers_dock_->isFloating() &&
      dockWidgetArea(plots_dock_) == Qt::RightDockWidgetArea && dockWidgetArea(layers_dock_) == Qt::RightDockWidgetArea)
    tabifyDockWidget(plots_dock_, layers_dock_);
}

void MainWindow::showDocks(const QStringList& names) {
  const std::pair<QString, QDockWidget*> docks[] = {{QStringLiteral("plots"), plots_dock_},
                                                    {QStringLiteral("layers"), layers_dock_}};
  for (const auto& [name, dock] : docks) dock->setVisible(names.contains(name));
  // The last one named is the tab in front.
  for (auto it = names.crbegin(); it != names.crend(); ++it)
    for (const auto& [name, dock] : docks)
      if (*it == name) {
        dock->raise();
        return;
      }
}

namespace {
const QString kGeometryKey = QStringLiteral("window/geometry");
const QString kStateKey = QStringLiteral("window/state");
constexpr int kLayoutVersion = 2;  // bump when the docks change, so an old arrangement is not restored
// A window manager's frame is not known before the window is first shown; this is more than the title
// bar and borders of the common ones (Openbox, Xfwm, Mutter, KWin at 100 %).
constexpr int kFrameAllowance_px = 40;
}  // namespace

void MainWindow::restoreLayout() {
  QSettings settings;
  if (!restoreGeometry(settings.value(kGeometryKey).toByteArray())) fitToScreen();
  if (restoreState(settings.value(kStateKey).toByteArray(), kLayoutVersion)) {
    controls_dock_->show();  // an old state must not hide STOP
    arrangeSideDocks();
  }
}

void MainWindow::saveLayout() const {
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState(kLayoutVersion));
}

void MainWindow::fitToScreen() {
  const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen();
  const QRect free = s ? s->availableGeometry() : QRect(0, 0, 1280, 800);
  resize(std::min(1280, free.width() - 8), std::min(800, free.height() - kFrameAllowance_px));
  move(free.topLeft());
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (layout_checked_) return;
  layout_checked_ = true;
  // Once the window manager has framed the window: a frame larger than the free area (a taller title
  // bar than allowed for) shrinks the window, so the status bar and STOP are never off-screen.
  QTimer::singleShot(300, this, [this] {
    if (isMaximized() || isFullScreen() || !screen()) return;
    const QRect free = screen()->availableGeometry();
    const QRect frame = frameGeometry();
    if (free.contains(frame)) return;
    const QSize extra = frame.size() - size();
    resize(std::min(width(), free.width() - extra.width()), std::min(height(), free.height() - extra.height()));
    move(std::clamp(x(), free.left(), std::max(free.left(), free.right() - frameGeometry().width())),
         std::clamp(y(), free.top(), std::max(free.top(), free.bottom() - frameGeometry().height())));
  });
}

void MainWindow::hideEvent(QHideEvent* event) {
  // Hidden on closing (and on minimising): the arrangement as the carer left it.
  if (!event->spontaneous()) saveLayout();
  QMainWindow::hideEvent(event);
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && centralWidget()) {
    // Every text is set where the widgets are built: build them again in the new language.
    menuBar()->clear();
    delete layers_dock_;  // it controls the cloud view that is rebuilt below
    layers_dock_ = nullptr;
    delete takeCentralWidget();
    delete controls_dock_;
    controls_dock_ = nullptr;
    for (QLabel* label : {camera_label_, arm_label_}) {
      statusBar()->removeWidget(label);
      delete label;
    }
    buildUi();
    if (stop_guard_) stop_guard_->setStopButton(stop_button_);
    have_frame_ = false;
    applyWash(wash_, step_);
    updateTitle();
    updateCameraStatus();
    // The session browser sets its texts when built too: build it again, on the same session.
    if (browser_) {
      const bool shown = browser_->isVisible();
      const std::int64_t selected = browser_->selectedSession();
      delete browser_;
      browser_ = nullptr;
      openSessionBrowser(shown)->selectSession(selected);
    }
  }
  QMainWindow::changeEvent(event);
}

void MainWindow::showProblem(const QString& title, const QString& text) {
  statusBar()->showMessage(text, 10000);
  if (qEnvironmentVariableIsSet("BATH_TEST_NO_DIALOGS")) return;  // tests read the status bar
  showMessage(this, QMessageBox::Warning, title, text);
}

void MainWindow::buildViewLayersDock() {
  layers_dock_ = new QDockWidget(tr("3-D view layers"), this);
  layers_dock_->setObjectName(QStringLiteral("viewLayersDock"));
  layers_panel_ = new ViewLayersPanel(cloud_view_, layers_dock_);
  auto* scroll = new QScrollArea(layers_dock_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(layers_panel_);
  layers_dock_->setWidget(scroll);
  addDockWidget(Qt::RightDockWidgetArea, layers_dock_);
  // Off by default so the carer's window stays as it is; a researcher's choice is remembered.
  layers_dock_->setVisible(QSettings().value(QStringLiteral("view3d/panelVisible"), false).toBool());
  // Open or closed, not on screen or not: behind the plots' tab it is still open.
  connect(layers_dock_->toggleViewAction(), &QAction::toggled, this,
          [](bool open) { QSettings().setValue(QStringLiteral("view3d/panelVisible"), open); });
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* new_action = file->addAction(tr("&New routine"), this, &MainWindow::newRoutine);
  new_action->setShortcut(QKeySequence::New);
  QAction* open = file->addAction(tr("&Open routine…"), this, &MainWindow::openRoutineDialog);
  open->setObjectName(QStringLiteral("openAction"));
  open->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  buildExamplesMenu(file);
  QAction* save = file->addAction(tr("&Save routine"), this, &MainWindow::saveRoutine);
  save->setShortcut(QKeySequence::Save);
  QAction* save_as = file->addAction(tr("Save routine &as…"), this, [this] { saveRoutineAsDialog(); });
  save_as->setObjectName(QStringLiteral("saveAsAction"));
  // Desktops without a standard Save As key get the common one.
  if (QKeySequence::keyBindings(QKeySequence::SaveAs).isEmpty())
    save_as->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  else
    save_as->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  QAction* picture = file->addAction(tr("Save &picture of the 3-D view…"), layers_panel_,
                                     &ViewLayersPanel::savePictureDialog);
  picture->setObjectName(QStringLiteral("savePictureAction"));
  QString no_picture;
  picture->setEnabled(layers_panel_->canSavePicture(&no_picture));
  picture->setToolTip(no_picture);
  QAction* sessions = file->addAction(tr("Sessions…"), this, [this] { openSessionBrowser(); });
  sessions->setObjectName(QStringLiteral("sessionsAction"));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_stack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_stack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  buildDevicesMenu(menuBar()->addMenu(tr("&Devices")));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset 3-D view"));
  reset->setObjectName(QStringLiteral("resetViewAction"));
  reset->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  connect(reset, &QAction::triggered, cloud_view_, &CloudView::resetView);
  QAction* layers = layers_dock_->toggleViewAction();
  layers->setObjectName(QStringLiteral("viewLayersAction"));
  view->addAction(layers);
  plots_dock_->setWindowTitle(tr("Plots"));
  QAction* plots = plots_dock_->toggleViewAction();
  plots->setText(tr("&Plots"));
  plots->setObjectName(QStringLiteral("plotsAction"));
  view->addAction(plots);

  QMenu* language = menuBar()->addMenu(tr("&Language"));
  auto* language_group = new QActionGroup(language);
  const QString current = savedLanguage();
  for (const LanguageChoice& choice : availableLanguages()) {
    QAction* a = language->addAction(choice.native_name);
    a->setCheckable(true);
    a->setChecked(choice.code == current);
    a->setObjectName(QStringLiteral("language_") + (choice.code.isEmpty() ? QStringLiteral("system") : choice.code));
    language_group->addAction(a);
    connect(a, &QAction::triggered, this, [code = choice.code] { applyLanguage(code); });
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* about = help->addAction(tr("&About"));
  about->setObjectName(QStringLiteral("aboutAction"));
  connect(about, &QAction::triggered, this, [this] {
    showMessage(this, QMessageBox::Information, tr("About Bath assistant"),
                tr("Bath assistant %1\nPlans washing paths on live depth data for an assistive bath robot.")
                    .arg(QApplication::applicationVersion()))
        ->setObjectName(QStringLiteral("aboutBox"));
  });
}

}  // namespace bath
