#include "widgets/view_layers_panel.h"

#include "widgets/dialogs.h"

#include "widgets/cloud_view.h"

#include <QCheckBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

#include <cmath>

namespace bath {
namespace {

QString settingsKey(const QString& name) { return QStringLiteral("view3d/") + name; }

// A small square in the layer's colour, beside its switch.
QLabel* swatch(const QColor& colour, QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setFixedSize(18, 18);
  label->setStyleSheet(QStringLiteral("QLabel { background: %1; border: 1px solid #555; border-radius: 3px; }")
                           .arg(colour.name()));
  return label;
}

}  // namespace

ViewLayersPanel::ViewLayersPanel(CloudView* view, QWidget* parent) : QWidget(parent), view_(view) {
  setObjectName(QStringLiteral("viewLayersPanel"));
  QSettings settings;
  auto* outer = new QVBoxLayout(this);

  auto* layers = new QGroupBox(tr("What the 3-D view shows"), this);
  auto* layer_rows = new QVBoxLayout(layers);
  for (CloudView::Layer layer : CloudView::allLayers()) {
    const QString key = CloudView::layerKey(layer);
    auto* row = new QHBoxLayout();
    row->addWidget(swatch(CloudView::layerColour(layer), layers));
    auto* box = new QCheckBox(CloudView::layerName(layer), layers);
    box->setObjectName(QStringLiteral("layer_") + key);
    box->setMinimumHeight(28);
    const bool on = settings.value(settingsKey(key), CloudView::layerOnByDefault(layer)).toBool();
    view_->setLayerVisible(layer, on);
    box->setChecked(on);
    connect(box, &QCheckBox::toggled, this, [this, layer, key](bool checked) {
      view_->setLayerVisible(layer, checked);
      QSettings().setValue(settingsKey(key), checked);
    });
    row->addWidget(box, 1);
    layer_rows->addLayout(row);
  }
  auto* colours = new QLabel(tr("Arrows: blue = surface normal, red = along the path, green = across it. "
                                "The target is thick, the arm's own pose light."),
                             layers);
  colours->setWordWrap(true);
  layer_rows->addWidget(colours);
  outer->addWidget(layers);

  auto* arrows = new QGroupBox(tr("Arrows and trail"), this);
  auto* form = new QFormLayout(arrows);
  auto* size = new QDoubleSpinBox(arrows);
  size->setObjectName(QStringLiteral("arrowSizeSpin"));
  size->setRange(1.0, 20.0);
  size->setSingleStep(0.5);
  size->setDecimals(1);
  size->setSuffix(tr(" cm"));
  view_->setArrowSize_cm(settings.value(settingsKey(QStringLiteral("arrowSize_cm")), view_->arrowSize_cm()).toDouble());
  size->setValue(view_->arrowSize_cm());
  connect(size, &QDoubleSpinBox::valueChanged, this, [this](double cm) {
    view_->setArrowSize_cm(cm);
    QSettings().setValue(settingsKey(QStringLiteral("arrowSize_cm")), view_->arrowSize_cm());
  });
  form->addRow(tr("Arrow length"), size);

  auto* stride = new QSpinBox(arrows);
  stride->setObjectName(QStringLiteral("arrowStrideSpin"));
  stride->setRange(1, 32);
  stride->setSuffix(tr(" path poses"));
  stride->setToolTip(tr("1 draws a frame at every pose of the path; larger numbers draw fewer."));
  view_->setArrowStride(settings.value(settingsKey(QStringLiteral("arrowStride")), view_->arrowStride()).toInt());
  stride->setValue(view_->arrowStride());
  connect(stride, &QSpinBox::valueChanged, this, [this](int k) {
    view_->setArrowStride(k);
    QSettings().setValue(settingsKey(QStringLiteral("arrowStride")), view_->arrowStride());
  });
  form->addRow(tr("One frame per"), stride);
  arrow_count_ = new QLabel(arrows);
  arrow_count_->setObjectName(QStringLiteral("arrowCountLabel"));
  form->addRow(QString(), arrow_count_);

  auto* trail = new QSpinBox(arrows);
  trail->setObjectName(QStringLiteral("trailSecondsSpin"));
  trail->setRange(1, 15);
  trail->setSuffix(tr(" s"));
  view_->setTrailSeconds(settings.value(settingsKey(QStringLiteral("trail_s")), view_->trailSeconds()).toDouble());
  trail->setValue(static_cast<int>(std::lround(view_->trailSeconds())));
  connect(trail, &QSpinBox::valueChanged, this, [this](int s) {
    view_->setTrailSeconds(s);
    QSettings().setValue(settingsKey(QStringLiteral("trail_s")), view_->trailSeconds());
  });
  form->addRow(tr("Trail length"), trail);
  outer->addWidget(arrows);

  auto* reset = new QPushButton(tr("Reset view"), this);
  reset->setObjectName(QStringLiteral("resetViewButton"));
  reset->setMinimumHeight(44);
  connect(reset, &QPushButton::clicked, view_, &CloudView::resetView);
  outer->addWidget(reset);

  save_button_ = new QPushButton(tr("Save picture of the 3-D view…"), this);
  save_button_->setObjectName(QStringLiteral("savePictureButton"));
  save_button_->setMinimumHeight(44);
  QString why;
  const bool can_save = canSavePicture(&why);
  save_button_->setEnabled(can_save);
  save_button_->setToolTip(can_save ? tr("Saves what the 3-D view shows now as a PNG picture.") : why);
  connect(save_button_, &QPushButton::clicked, this, &ViewLayersPanel::savePictureDialog);
  outer->addWidget(save_button_);
  save_result_ = new QLabel(this);
  save_result_->setObjectName(QStringLiteral("savePictureResult"));
  save_result_->setWordWrap(true);
  save_result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  outer->addWidget(save_result_);
  outer->addStretch(1);

  connect(view_, &CloudView::layersChanged, this, &ViewLayersPanel::refreshCounts);
  refreshCounts();
}

bool ViewLayersPanel::canSavePicture(QString* why) const {
  if (view_->showsCloud()) return true;
  if (why) *why = view_->messageText();
  return false;
}

void ViewLayersPanel::refreshCounts() {
  arrow_count_->setText(tr("%n frame(s) along the path now", "", static_cast<int>(view_->previewArrowCount())));
}

void ViewLayersPanel::savePictureDialog() {
  const QString suggested =
      QStringLiteral("3d-view-") + QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")) +
      QStringLiteral(".png");
  askSavePath(this, FileKind::Picture, [this] { return tr("Save picture of the 3-D view"); }, suggested,
              [this] { return tr("PNG pictures (*.png)"); },
              [this](const QString& path) {
                savePictureTo(path.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive) ? path
                                                                                          : path + QStringLiteral(".png"));
              });
}

bool ViewLayersPanel::savePictureTo(const QString& path) {
  QString error;
  const bool ok = view_->savePicture(path, &error);
  save_result_->setText(ok ? tr("Saved %1").arg(QDir::toNativeSeparators(path)) : error);
  return ok;
}

}  // namespace bath
