#include "widgets/routine_panel.h"

#include "engine/path_library.h"
#include "widgets/path_canvas.h"
#include "widgets/routine_preview.h"

#include <QButtonGroup>
#include <QCoreApplication>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPainter>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace bath {
namespace {

constexpr int kSpeedStepsPerCm = 2;  // the slider moves in 0.5 cm/s steps
const QSize kThumbSize(40, 40);
constexpr int kGalleryColumns = 2;
// Two columns of body regions and of canvas buttons: three do not fit the panel's width in Italian or Greek.
constexpr int kRegionColumns = 2;

QGroupBox* stepBox(const QString& title, QWidget* parent) {
  auto* box = new QGroupBox(title, parent);
  box->setStyleSheet(QStringLiteral("QGroupBox { font-size: 13pt; font-weight: bold; }"));
  box->setContentsMargins(4, 8, 4, 4);
  return box;
}

}  // namespace

QVector<QPair<QString, QString>> RoutinePanel::regionPresets() {
  return {{QStringLiteral("back"), tr("Back")},
          {QStringLiteral("left-upper-arm"), tr("Left upper arm")},
          {QStringLiteral("right-upper-arm"), tr("Right upper arm")},
          {QStringLiteral("left-lower-leg"), tr("Left lower leg")},
          {QStringLiteral("right-lower-leg"), tr("Right lower leg")},
          {QStringLiteral("custom"), tr("Own area")}};
}

QString RoutinePanel::pathLabel(const QString& name) {
  static const QHash<QString, const char*> labels = {
      {QStringLiteral("sinusoid"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Waves")},
      {QStringLiteral("raster"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Rows")},
      {QStringLiteral("columns"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Strokes along")},
      {QStringLiteral("spiral"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Spiral")},
      {QStringLiteral("circles"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Circles")},
      {QStringLiteral("stroke-vertical"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Up and down")},
      {QStringLiteral("stroke-horizontal"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Side to side")},
      {QStringLiteral("bands"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Bands round")},
      {QStringLiteral("helix"), QT_TRANSLATE_NOOP("bath::RoutinePanel", "Helix")},
  };
  if (name == QLatin1String("custom")) return tr("My own");
  const auto it = labels.find(name);
  return it == labels.end() ? name : QCoreApplication::translate("bath::RoutinePanel", it.value());
}

RoutinePanel::RoutinePanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("routinePanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);

  // The wash's steps, in order.
  auto* steps_box = stepBox(tr("Washing steps"), this);
  auto* steps_layout = new QVBoxLayout(steps_box);
  step_list_ = new QListWidget(steps_box);
  step_list_->setObjectName(QStringLiteral("stepList"));
  step_list_->setAccessibleName(tr("Washing steps, in order"));
  step_list_->setMaximumHeight(120);
  steps_layout->addWidget(step_list_);
  auto* step_buttons = new QGridLayout();
  step_add_ = new QPushButton(tr("Add step"), steps_box);
  step_add_->setObjectName(QStringLiteral("stepAdd"));
  step_duplicate_ = new QPushButton(tr("Duplicate"), steps_box);
  step_duplicate_->setObjectName(QStringLiteral("stepDuplicate"));
  step_remove_ = new QPushButton(tr("Remove"), steps_box);
  step_remove_->setObjectName(QStringLiteral("stepRemove"));
  step_up_ = new QPushButton(tr("Earlier"), steps_box);
  step_up_->setObjectName(QStringLiteral("stepUp"));
  step_up_->setToolTip(tr("Wash this step earlier"));
  step_down_ = new QPushButton(tr("Later"), steps_box);
  step_down_->setObjectName(QStringLiteral("stepDown"));
  step_down_->setToolTip(tr("Wash this step later"));
  const QPair<QPushButton*, StepCommand> commands[] = {{step_add_, StepCommand::Add},
                                                       {step_duplicate_, StepCommand::Duplicate},
                                                       {step_remove_, StepCommand::Remove},
                                                       {step_up_, StepCommand::MoveUp},
                                                       {step_down_, StepCommand::MoveDown}};
  int command_index = 0;
  for (const auto& [button, command] : commands) {
    button->setMinimumHeight(36);
    step_buttons->addWidget(button, command_index / 3, command_index % 3);
    ++command_index;
    connect(button, &QPushButton::clicked, this, [this, c = command] { emit stepCommand(c); });
  }
  steps_layout->addLayout(step_buttons);
  layout->addWidget(steps_box);
  connect(step_list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (updating_ || row < 0 || row == selected_step_) return;
    selected_step_ = row;
    refreshStepButtons();
    emit stepSelected(row);
  });

  // 1 Body region
  auto* region_box = stepBox(tr("1  Body region"), this);
  auto* region_layout = new QVBoxLayout(region_box);
  auto* region_grid = new QGridLayout();
  region_group_ = new QButtonGroup(this);
  region_group_->setExclusive(true);
  const auto presets = regionPresets();
  for (int i = 0; i < presets.size(); ++i) {
    auto* b = new QPushButton(presets[i].second, region_box);
    b->setObjectName(QStringLiteral("region_") + presets[i].first);
    b->setCheckable(true);
    b->setMinimumHeight(44);
    b->setProperty("preset", presets[i].first);
    region_group_->addButton(b, i);
    region_grid->addWidget(b, i / kRegionColumns, i % kRegionColumns);
  }
  region_layout->addLayout(region_grid);
  region_box->setToolTip(tr("To adjust, drag a box on the depth image."));
  region_summary_ = new QLabel(region_box);
  region_summary_->setObjectName(QStringLiteral("regionSummary"));
  region_summary_->setWordWrap(true);
  region_summary_->setVisible(false);
  region_layout->addWidget(region_summary_);
  layout->addWidget(region_box);
  connect(region_group_, &QButtonGroup::idClicked, this, [this](int id) {
    RoutineDocument r = routine_;
    r.region_preset = regionPresets().value(id).first;
    r.region_rect = QRect();
    emitEdit(r, tr("choose body region"));
  });

  // 2 Washing path
  auto* path_box = stepBox(tr("2  Washing path"), this);
  auto* path_layout = new QVBoxLayout(path_box);
  auto* gallery = new QGridLayout();
  path_group_ = new QButtonGroup(this);
  path_group_->setExclusive(true);
  int column = 0;
  int row = 0;
  for (const PathInfo& info : libraryPaths()) {
    std::string error;
    const auto path = makeLibraryPath(info.name, &error);
    if (!path) continue;
    const QString name = QString::fromStdString(info.name);
    auto* b = new QToolButton(path_box);
    b->setObjectName(QStringLiteral("path_") + name);
    b->setCheckable(true);
    b->setToolButtonStyle(Qt::ToolButtonIconOnly);
    b->setIcon(QIcon(pathThumbnail(toQPoints(path->points()), kThumbSize)));
    b->setIconSize(kThumbSize);
    b->setText(pathLabel(name));
    b->setAccessibleName(pathLabel(name));
    b->setToolTip(pathLabel(name));
    b->setProperty("path", name);
    path_group_->addButton(b);
    gallery->addWidget(b, row, column);
    if (++column == kGalleryColumns) {
      column = 0;
      ++row;
    }
  }
  own_path_button_ = new QToolButton(path_box);
  own_path_button_->setObjectName(QStringLiteral("path_custom"));
  own_path_button_->setCheckable(true);
  own_path_button_->setToolButtonStyle(Qt::ToolButtonIconOnly);
  own_path_button_->setIconSize(kThumbSize);
  own_path_button_->setText(tr("My own"));
  own_path_button_->setAccessibleName(tr("My own"));
  own_path_button_->setToolTip(tr("My own (draw it first)"));
  {
    QPixmap empty(kThumbSize);
    empty.fill(QColor(250, 250, 247));
    QPainter p(&empty);
    p.setPen(QPen(QColor(150, 150, 150), 1.0, Qt::DashLine));
    p.drawRect(QRectF(2.5, 2.5, kThumbSize.width() - 5.0, kThumbSize.height() - 5.0));
    p.drawText(empty.rect(), Qt::AlignCenter, QStringLiteral("?"));
    p.end();
    own_path_button_->setIcon(QIcon(empty));
  }
  own_path_button_->setProperty("path", QStringLiteral("custom"));
  own_path_button_->setEnabled(false);
  path_group_->addButton(own_path_button_);
  gallery->addWidget(own_path_button_, row, column);
  gallery->setRowStretch(row + 1, 1);
  connect(path_group_, &QButtonGroup::buttonClicked, this, [this](QAbstractButton* b) {
    RoutineDocument r = routine_;
    r.path_name = b->property("path").toString();
    r.path_params.clear();  // a file's settings were the old path's
    emitEdit(r, tr("choose washing path"));
  });

  path_name_label_ = new QLabel(path_box);
  path_name_label_->setObjectName(QStringLiteral("pathNameLabel"));
  path_name_label_->setWordWrap(true);
  path_layout->addWidget(path_name_label_);
  auto* canvas_row = new QHBoxLayout();
  canvas_row->addLayout(gallery);
  canvas_ = new PathCanvas(path_box);
  canvas_->setFixedSize(196, 196);
  canvas_row->addWidget(canvas_, 1);
  path_layout->addLayout(canvas_row);
  canvas_hint_ = new QLabel(path_box);
  canvas_hint_->setObjectName(QStringLiteral("canvasHint"));
  canvas_hint_->setWordWrap(true);
  canvas_hint_->setStyleSheet(QStringLiteral("color: #5d4037; font-weight: bold;"));
  canvas_hint_->hide();
  path_layout->addWidget(canvas_hint_);
  auto* canvas_buttons = new QGridLayout();
  draw_button_ = new QPushButton(tr("Draw my own"), path_box);
  draw_button_->setObjectName(QStringLiteral("drawButton"));
  draw_button_->setCheckable(true);
  area_button_ = new QPushButton(tr("Sensitive area"), path_box);
  area_button_->setToolTip(tr("Mark an injured or sensitive area to keep away from (hold Shift for an oval)"));
  area_button_->setObjectName(QStringLiteral("addAreaButton"));
  area_button_->setCheckable(true);
  clear_areas_button_ = new QPushButton(tr("Remove areas"), path_box);
  clear_areas_button_->setObjectName(QStringLiteral("clearAreasButton"));
  int index = 0;
  for (QPushButton* b : {draw_button_, area_button_, clear_areas_button_}) {
    b->setMinimumHeight(44);
    canvas_buttons->addWidget(b, index / 2, index % 2);
    ++index;
  }
  path_layout->addLayout(canvas_buttons);
  layout->addWidget(path_box);
  connect(draw_button_, &QPushButton::toggled, this, [this](bool on) {
    if (on) area_button_->setChecked(false);
    setCanvasMode(on ? PathCanvas::Mode::Draw : PathCanvas::Mode::View);
  });
  connect(area_button_, &QPushButton::toggled, this, [this](bool on) {
    if (on) draw_button_->setChecked(false);
    setCanvasMode(on ? PathCanvas::Mode::AddArea : PathCanvas::Mode::View);
  });
  connect(clear_areas_button_, &QPushButton::clicked, this, [this] {
    RoutineDocument r = routine_;
    r.sensitive_areas.clear();
    emitEdit(r, tr("remove sensitive areas"));
  });
  connect(canvas_, &PathCanvas::areaAdded, this, [this](const SensitiveArea& area) {
    RoutineDocument r = routine_;
    r.sensitive_areas.append(area);
    area_button_->setChecked(false);
    emitEdit(r, tr("add sensitive area"));
  });
  connect(canvas_, &PathCanvas::drawingFinished, this, [this](const QVector<QPointF>& points, const QVector<double>& times) {
    draw_button_->setChecked(false);
    emit drawingFinished(points, times);
  });

  // 3 Speed
  auto* speed_box = stepBox(tr("3  Speed"), this);
  auto* speed_layout = new QGridLayout(speed_box);
  speed_slider_ = new QSlider(Qt::Horizontal, speed_box);
  speed_slider_->setObjectName(QStringLiteral("speedSlider"));
  speed_slider_->setAccessibleName(tr("Speed on the body"));
  speed_slider_->setRange(static_cast<int>(RoutineDocument::kMinSpeed_cm_s * kSpeedStepsPerCm),
                          static_cast<int>(RoutineDocument::kMaxSpeed_cm_s * kSpeedStepsPerCm));
  speed_slider_->setPageStep(kSpeedStepsPerCm);
  speed_slider_->setMinimumHeight(44);
  speed_label_ = new QLabel(speed_box);
  speed_label_->setObjectName(QStringLiteral("speedLabel"));
  speed_label_->setMinimumWidth(90);
  speed_layout->addWidget(speed_slider_, 0, 0, 1, 2);
  speed_layout->addWidget(speed_label_, 0, 2);
  speed_layout->setVerticalSpacing(2);
  speed_layout->addWidget(new QLabel(tr("Repeat"), speed_box), 1, 0, Qt::AlignRight);
  repetitions_ = new QSpinBox(speed_box);
  repetitions_->setObjectName(QStringLiteral("repetitions"));
  repetitions_->setAccessibleName(tr("Number of times"));
  repetitions_->setRange(1, RoutineDocument::kMaxRepetitions);
  repetitions_->setMinimumHeight(44);
  repetitions_->setMinimumWidth(70);
  speed_layout->addWidget(repetitions_, 1, 1);
  speed_layout->addWidget(new QLabel(tr("times"), speed_box), 1, 2);
  duration_label_ = new QLabel(speed_box);
  duration_label_->setObjectName(QStringLiteral("durationLabel"));
  duration_label_->setWordWrap(true);
  speed_layout->addWidget(duration_label_, 2, 0, 1, 3);
  layout->addWidget(speed_box);
  connect(speed_slider_, &QSlider::valueChanged, this, [this](int v) {
    if (updating_) return;
    RoutineDocument r = routine_;
    r.speed_cm_s = static_cast<double>(v) / kSpeedStepsPerCm;
    emitEdit(r, tr("change speed"));
  });
  connect(repetitions_, &QSpinBox::valueChanged, this, [this](int v) {
    if (updating_) return;
    RoutineDocument r = routine_;
    r.repetitions = v;
    emitEdit(r, tr("change repetitions"));
  });

  setExpectedDuration(-1.0);
  refresh();
}

void RoutinePanel::setCanvasMode(PathCanvas::Mode mode) {
  canvas_->setMode(mode);
  canvas_hint_->setText(PathCanvas::hint(mode));
  canvas_hint_->setVisible(mode != PathCanvas::Mode::View);
}

void RoutinePanel::emitEdit(const RoutineDocument& changed, const QString& what) {
  if (changed == routine_) return;
  routine_ = changed;
  refresh();
  emit routineEdited(routine_, what);
}

void RoutinePanel::setRoutine(const RoutineDocument& routine) {
  routine_ = routine;
  refresh();
}

void RoutinePanel::refresh() {
  updating_ = true;
  const auto presets = regionPresets();
  for (int i = 0; i < presets.size(); ++i)
    region_group_->button(i)->setChecked(presets[i].first == routine_.region_preset);
  own_path_button_->setEnabled(!routine_.drawn_points.isEmpty());
  if (!routine_.drawn_points.isEmpty())
    own_path_button_->setIcon(QIcon(pathThumbnail(routine_.drawn_points, kThumbSize)));
  for (QAbstractButton* b : path_group_->buttons()) {
    const bool chosen = b->property("path").toString() == routine_.path_name;
    b->setChecked(chosen);
    if (chosen) path_name_label_->setText(tr("Chosen: %1").arg(b->text()));
  }
  speed_slider_->setValue(static_cast<int>(std::lround(routine_.speed_cm_s * kSpeedStepsPerCm)));
  speed_label_->setText(tr("%1 cm/s").arg(QLocale().toString(routine_.speed_cm_s, 'f', 1)));
  repetitions_->setValue(routine_.repetitions);
  canvas_->setSensitiveAreas(routine_.sensitive_areas);
  clear_areas_button_->setEnabled(!routine_.sensitive_areas.isEmpty());
  updating_ = false;
}

void RoutinePanel::setPathPoints(const QVector<QPointF>& points) { canvas_->setPath(points); }
void RoutinePanel::setPlannedPoints(const QVector<QPointF>& points) { canvas_->setPlanned(points); }

void RoutinePanel::setRegionSummary(const QString& text, bool ok) {
  region_summary_->setText(text);
  region_summary_->setVisible(!text.isEmpty());
  region_summary_->setStyleSheet(ok ? QString() : QStringLiteral("color: #b71c1c; font-weight: bold;"));
}

void RoutinePanel::setExpectedDuration(double seconds) {
  if (seconds < 0.0 || !std::isfinite(seconds)) {
    duration_label_->setText(tr("Time needed: shown once the body region is found"));
    return;
  }
  const int total = static_cast<int>(std::lround(seconds));
  duration_label_->setText(
      tr("Time needed: about %1 min %2 s").arg(total / 60).arg(total % 60, 2, 10, QLatin1Char('0')));
}

QString RoutinePanel::stepLabel(int index, const RoutineDocument& step) {
  QString region = step.region_preset;
  for (const auto& [id, label] : regionPresets())
    if (id == step.region_preset) region = label;
  return tr("%1. %2 — %3").arg(index + 1).arg(region, pathLabel(step.path_name));
}

void RoutinePanel::setSteps(const QStringList& labels, int selected) {
  updating_ = true;
  selected_step_ = std::clamp(selected, 0, std::max(0, static_cast<int>(labels.size()) - 1));
  if (step_list_->count() != labels.size()) {
    step_list_->clear();
    step_list_->addItems(labels);
  } else {
    for (int i = 0; i < labels.size(); ++i)
      if (step_list_->item(i)->text() != labels[i]) step_list_->item(i)->setText(labels[i]);
  }
  step_list_->setCurrentRow(selected_step_);
  updating_ = false;
  refreshStepButtons();
}

void RoutinePanel::refreshStepButtons() {
  const int n = step_list_->count();
  step_add_->setEnabled(editable_ && n < WashDocument::kMaxSteps);
  step_duplicate_->setEnabled(editable_ && n < WashDocument::kMaxSteps);
  step_remove_->setEnabled(editable_ && n > 1);
  step_up_->setEnabled(editable_ && selected_step_ > 0);
  step_down_->setEnabled(editable_ && selected_step_ + 1 < n);
}

void RoutinePanel::setEditable(bool editable) {
  editable_ = editable;
  for (QWidget* w : findChildren<QWidget*>()) {
    if (qobject_cast<QAbstractButton*>(w) || qobject_cast<QSlider*>(w) || qobject_cast<QSpinBox*>(w)) w->setEnabled(editable);
  }
  if (editable) refresh();
  canvas_->setEnabled(editable);
  // While washing, the list still shows each step's progress, but another step cannot be chosen.
  step_list_->setEnabled(editable);
  refreshStepButtons();
}

}  // namespace bath
