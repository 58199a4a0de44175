// The app's dialogs, all non-modal: a modal window would make Qt drop every click on the main
// window, the STOP button's included (widgets/stop_guard.h). Each helper shows its dialog and
// returns at once; the answer arrives through the callback, on the GUI thread, later.
// File dialogs start in the folder last used for that kind of file (remembered in QSettings),
// else in the user's documents folder — never in the program's working directory.
#pragma once

#include <QMessageBox>
#include <QString>

#include <functional>

class QFileDialog;
class QWidget;

namespace bath {

enum class FileKind { Routine, Recording, PointCloud, Picture, Csv };

// The folder a file dialog for `kind` opens in.
QString startFolder(FileKind kind);
// Remembers the folder of `path` for `kind`.
void rememberFolder(FileKind kind, const QString& path);

// A text in the language of the moment (a lambda calling tr()): a dialog left open while the
// language changes asks for its title and file filter again.
using TranslatedText = std::function<QString()>;

// Asks for a file to open (or a folder, for FileKind::Recording). `done` gets the chosen path; it
// is not called when the person cancels. One dialog per kind and parent: asking again raises it.
QFileDialog* askOpenPath(QWidget* parent, FileKind kind, TranslatedText title, TranslatedText filter,
                         std::function<void(const QString&)> done);
// Asks where to save. `suggested` is a file name (or a path, whose folder then wins). The dialog
// asks before overwriting.
QFileDialog* askSavePath(QWidget* parent, FileKind kind, TranslatedText title, const QString& suggested,
                         TranslatedText filter, std::function<void(const QString&)> done);

// A message the person reads and closes; nothing waits for it.
QMessageBox* showMessage(QWidget* parent, QMessageBox::Icon icon, const QString& title, const QString& text);
// A question with the given buttons; `done` gets the button pressed (Cancel, or Escape-equivalent,
// when the box is closed without an answer).
QMessageBox* askQuestion(QWidget* parent, const QString& title, const QString& text, QMessageBox::StandardButtons buttons,
                         QMessageBox::StandardButton default_button,
                         std::function<void(QMessageBox::StandardButton)> done);

}  // namespace bath
