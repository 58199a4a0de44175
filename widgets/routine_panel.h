// The carer's routine, top to bottom: the wash's steps in order (add, duplicate, remove, move up or
// down; selecting one edits it below), then the selected step's body region, washing path and speed.
// Edits a RoutineDocument (the selected step); every change is reported as a whole new routine so
// the window can put it on the undo stack. The list's commands go to the window, which owns the wash.
#pragma once

#include "widgets/path_canvas.h"
#include "widgets/routine_document.h"

#include <QWidget>

class QButtonGroup;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;
class QToolButton;

namespace bath {


class RoutinePanel : public QWidget {
  Q_OBJECT
 public:
  enum class StepCommand { Add, Duplicate, Remove, MoveUp, MoveDown };

  explicit RoutinePanel(QWidget* parent = nullptr);

  // Shows a routine (after open, undo or redo) without emitting routineEdited.
  void setRoutine(const RoutineDocument& routine);
  const RoutineDocument& routine() const { return routine_; }
  PathCanvas* canvas() const { return canvas_; }

  // The canonical points of the path currently chosen, for the canvas and the preview.
  void setPathPoints(const QVector<QPointF>& points);
  void setPlannedPoints(const QVector<QPointF>& points);
  // What the segmentation found, in plain words (or why it found nothing).
  void setRegionSummary(const QString& text, bool ok);
  // Expected duration of the whole routine, or a negative value when not known yet.
  void setExpectedDuration(double seconds);
  // While the arm moves the routine cannot be edited.
  void setEditable(bool editable);
  // The wash's steps as the list shows them (one line each) and the selected one.
  void setSteps(const QStringList& labels, int selected);
  int selectedStep() const { return selected_step_; }
  QListWidget* stepList() const { return step_list_; }
  // One line for a step in the list: "2. Left upper arm — Waves".
  static QString stepLabel(int index, const RoutineDocument& step);

  // Region preset identifiers and their labels, in the order shown.
  static QVector<QPair<QString, QString>> regionPresets();
  // A washing path's name for people ("sinusoid" -> "Waves", "custom" -> "My own"), as its button says.
  static QString pathLabel(const QString& name);

 signals:
  void routineEdited(const RoutineDocument& routine, const QString& what);
  void drawingFinished(const QVector<QPointF>& points, const QVector<double>& times_s);
  void stepSelected(int index);
  void stepCommand(bath::RoutinePanel::StepCommand command);

 private:
  // The canvas's mode and its hint under it.
  void setCanvasMode(PathCanvas::Mode mode);
  void emitEdit(const RoutineDocument& changed, const QString& what);
  void refresh();

  void refreshStepButtons();

  RoutineDocument routine_;
  QListWidget* step_list_ = nullptr;
  QPushButton* step_add_ = nullptr;
  QPushButton* step_duplicate_ = nullptr;
  QPushButton* step_remove_ = nullptr;
  QPushButton* step_up_ = nullptr;
  QPushButton* step_down_ = nullptr;
  int selected_step_ = 0;
  bool editable_ = true;
  QButtonGroup* region_group_ = nullptr;
  QLabel* region_summary_ = nullptr;
  QButtonGroup* path_group_ = nullptr;
  QToolButton* own_path_button_ = nullptr;
  QLabel* path_name_label_ = nullptr;
  PathCanvas* canvas_ = nullptr;
  QLabel* canvas_hint_ = nullptr;
  QPushButton* draw_button_ = nullptr;
  QPushButton* area_button_ = nullptr;
  QPushButton* clear_areas_button_ = nullptr;
  QSlider* speed_slider_ = nullptr;
  QLabel* speed_label_ = nullptr;
  QSpinBox* repetitions_ = nullptr;
  QLabel* duration_label_ = nullptr;
  bool updating_ = false;
};

}  // namespace bath
