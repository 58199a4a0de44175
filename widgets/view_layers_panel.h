// The researcher's panel for the 3-D view: a switch per layer (with its colour, so it doubles as a
// legend), arrow length and density, trail length, Reset view and Save picture. Settings are kept in
// QSettings under "view3d/" and applied to the view when the panel is made.
#pragma once

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace bath {

class CloudView;

class ViewLayersPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ViewLayersPanel(CloudView* view, QWidget* parent = nullptr);

  // Whether a picture can be saved here; *why says why not (no OpenGL on this display).
  bool canSavePicture(QString* why) const;

 public slots:
  // Asks where to save (a file dialog), then saves.
  void savePictureDialog();
  // Saves the picture to `path`; the result is shown in the panel. False when it could not be saved.
  bool savePictureTo(const QString& path);

 private:
  void refreshCounts();

  CloudView* view_ = nullptr;
  QLabel* arrow_count_ = nullptr;
  QLabel* save_result_ = nullptr;
  QPushButton* save_button_ = nullptr;
};

}  // namespace bath
