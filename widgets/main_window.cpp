#include "widgets/main_window.h"

#include "widgets/cloud_view.h"
#include "widgets/depth_image_view.h"
#include "widgets/language.h"
#include "widgets/routine_panel.h"

#include <QAction>
#include <QActionGroup>
#include <QEvent>
#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QUndoStack>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>

namespace bath {
namespace {
constexpr int kRenderPeriod_ms = 33;  // one repaint timer for every view (~30 Hz)
}

MainWindow::MainWindow(Engine& engine, std::unique_ptr<Camera> camera, QWidget* parent)
    : QMainWindow(parent), engine_(engine), camera_(std::move(camera)) {
  setWindowTitle(tr("Bath assistant"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/bathassist.svg")));

  undo_stack_ = new QUndoStack(this);
  connect(undo_stack_, &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  buildUi();

  for (const QKeySequence& key : {QKeySequence(Qt::Key_Space), QKeySequence(Qt::Key_Escape)}) {
    auto* shortcut = new QShortcut(key, this);
    shortcut->setContext(Qt::ApplicationShortcut);
    connect(shortcut, &QShortcut::activated, this, &MainWindow::stopEverything);
  }

  render_timer_ = new QTimer(this);
  render_timer_->setInterval(kRenderPeriod_ms);
  connect(render_timer_, &QTimer::timeout, this, &MainWindow::pollCamera);
  render_timer_->start();

  if (camera_) camera_->start();
  updateCameraStatus();
  applyRoutine(routine_);
  undo_stack_->setClean();
  updateTitle();
  resize(1280, 800);
}

MainWindow::~MainWindow() {
  if (camera_) camera_->stop();
}

void MainWindow::buildUi() {
  auto* central = new QWidget(this);
  auto* outer = new QVBoxLayout(central);
  outer->setContentsMargins(8, 8, 8, 8);

  auto* splitter = new QSplitter(Qt::Horizontal, central);
  auto* scroll = new QScrollArea(splitter);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  routine_panel_ = new RoutinePanel(scroll);
  scroll->setWidget(routine_panel_);
  scroll->setMinimumWidth(routine_panel_->sizeHint().width() + 16);
  splitter->addWidget(scroll);
  connect(routine_panel_, &RoutinePanel::routineEdited, this, &MainWindow::onRoutineEdited);
  connect(routine_panel_, &RoutinePanel::drawingFinished, this, &MainWindow::onDrawingFinished);
  cloud_view_ = new CloudView(splitter);
  cloud_view_->setAccessibleName(tr("3-D view of the camera"));
  depth_view_ = new DepthImageView(splitter);
  splitter->addWidget(cloud_view_);
  splitter->addWidget(depth_view_);
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 3);
  splitter->setStretchFactor(2, 2);
  splitter->setSizes({380, 520, 360});
  splitter->setChildrenCollapsible(false);
  outer->addWidget(splitter, 1);

  // The bottom bar: state in plain words, and STOP — the largest control, always in the same place.
  auto* bar = new QHBoxLayout();
  state_label_ = new QLabel(tr("Ready. Nothing is moving."), central);
  state_label_->setObjectName(QStringLiteral("stateLabel"));
  state_label_->setStyleSheet(QStringLiteral("font-size: 15pt;"));
  state_label_->setWordWrap(true);
  bar->addWidget(state_label_, 1);
  stop_button_ = new QPushButton(tr("STOP"), central);
  stop_button_->setObjectName(QStringLiteral("stopButton"));
  stop_button_->setAccessibleName(tr("Stop the arm"));
  stop_button_->setToolTip(tr("Stops the arm at once (Space or Esc)"));
  stop_button_->setMinimumSize(240, 72);
  stop_button_->setFocusPolicy(Qt::StrongFocus);
  stop_button_->setStyleSheet(QStringLiteral(
      "QPushButton { background: #c62828; color: white; font-size: 22pt; font-weight: bold;"
      " border-radius: 10px; padding: 8px 28px; }"
      "QPushButton:focus { border: 4px solid #ffd54f; }"
      "QPushButton:pressed { background: #8e0000; }"));
  connect(stop_button_, &QPushButton::clicked, this, &MainWindow::stopEverything);
  bar->addWidget(stop_button_);
  outer->addLayout(bar);
  setCentralWidget(central);

  camera_label_ = new QLabel(this);
  camera_label_->setObjectName(QStringLiteral("cameraLabel"));
  statusBar()->addPermanentWidget(camera_label_);
  buildMenus();
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && centralWidget()) {
    // Every text is set where the widgets are built: build them again in the new language.
    menuBar()->clear();
    delete takeCentralWidget();
    statusBar()->removeWidget(camera_label_);
    delete camera_label_;
    buildUi();
    have_frame_ = false;
    applyRoutine(routine_);
    updateTitle();
    updateCameraStatus();
  }
  QMainWindow::changeEvent(event);
}

void MainWindow::showProblem(const QString& title, const QString& text) {
  statusBar()->showMessage(text, 10000);
  if (qEnvironmentVariableIsSet("BATH_TEST_NO_DIALOGS")) return;  // tests never block on a dialog
  QMessageBox::warning(this, title, text);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* new_action = file->addAction(tr("&New routine"), this, &MainWindow::newRoutine);
  new_action->setShortcut(QKeySequence::New);
  QAction* open = file->addAction(tr("&Open routine…"), this, &MainWindow::openRoutineDialog);
  open->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  QAction* save = file->addAction(tr("&Save routine"), this, &MainWindow::saveRoutine);
  save->setShortcut(QKeySequence::Save);
  QAction* save_as = file->addAction(tr("Save routine &as…"), this, &MainWindow::saveRoutineAsDialog);
  save_as->setShortcut(QKeySequence::SaveAs);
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

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset 3-D view"));
  reset->setObjectName(QStringLiteral("resetViewAction"));
  reset->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  connect(reset, &QAction::triggered, cloud_view_, &CloudView::resetView);

  QMenu* language = menuBar()->addMenu(tr("&Language"));
  auto* language_group = new QActionGroup(language);
  const QString current = savedLanguage();
  for (const LanguageChoice& choice : availableLanguages()) {
    QAction* a = language->addAction(choice.native_name);
    a->setCheckable(true);
    a->setChecked(choice.code == current);
    a->setData(choice.code);
    a->setObjectName(QStringLiteral("language_") + (choice.code.isEmpty() ? QStringLiteral("system") : choice.code));
    language_group->addAction(a);
    connect(a, &QAction::triggered, this, [code = choice.code] { applyLanguage(code); });
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* about = help->addAction(tr("&About"));
  connect(about, &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About Bath assistant"),
                       tr("Bath assistant %1\nPlans washing paths on live depth data for an assistive bath robot.")
                           .arg(QApplication::applicationVersion()));
  });
}

void MainWindow::stopEverything() {
  engine_.stop();
  state_label_->setText(tr("Stopped by you. Nothing is moving."));
}

void MainWindow::pollCamera() {
  if (!camera_) return;
  const DepthFramePtr frame = camera_->latest();
  if (frame && (!have_frame_ || frame->sequence != last_sequence_)) {
    have_frame_ = true;
    last_sequence_ = frame->sequence;
    const auto now = Clock::now();
    frame_times_.push_back(now);
    while (!frame_times_.empty() && now - frame_times_.front() > std::chrono::seconds(2)) frame_times_.pop_front();
    if (frame_times_.size() >= 2) {
      const double span_s = std::chrono::duration<double>(frame_times_.back() - frame_times_.front()).count();
      fps_ = span_s > 0.0 ? static_cast<double>(frame_times_.size() - 1) / span_s : 0.0;
    }
    cloud_view_->setFrame(frame);
    depth_view_->setFrame(frame);
  }
  updateCameraStatus();
}

void MainWindow::updateCameraStatus() {
  if (!camera_) {
    camera_label_->setText(tr("No camera connected"));
    return;
  }
  const SourceStatus status = camera_->status();
  const QString name = QString::fromStdString(camera_->description());
  switch (status.state) {
    case SourceState::Running:
      camera_label_->setText(tr("Camera: %1 · %2 frames/s").arg(name).arg(fps_, 0, 'f', 0));
      break;
    case SourceState::Paused: camera_label_->setText(tr("Camera: %1 · paused").arg(name)); break;
    case SourceState::Ended: camera_label_->setText(tr("Camera: %1 · recording ended").arg(name)); break;
    case SourceState::Error:
      camera_label_->setText(tr("Camera problem: %1").arg(QString::fromStdString(status.message)));
      break;
    case SourceState::Stopped: camera_label_->setText(tr("Camera: %1 · stopped").arg(name)); break;
  }
}

}  // namespace bath
