#include "widgets/dialogs.h"

#include <QAbstractButton>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QWidget>

namespace bath {
namespace {

QString kindKey(FileKind kind) {
  switch (kind) {
    case FileKind::Routine: return QStringLiteral("routine");
    case FileKind::Recording: return QStringLiteral("recording");
    case FileKind::PointCloud: return QStringLiteral("pointCloud");
    case FileKind::Picture: return QStringLiteral("picture");
    case FileKind::Csv: return QStringLiteral("csv");
  }
  return QStringLiteral("other");
}

QString settingsKey(FileKind kind) { return QStringLiteral("dialogs/folder/") + kindKey(kind); }

QFileDialog* existing(QWidget* parent, const QString& name) {
  if (!parent) return nullptr;
  for (QFileDialog* d : parent->findChildren<QFileDialog*>(name, Qt::FindDirectChildrenOnly))
    if (d->isVisible()) return d;
  return nullptr;
}

// Retitles its dialog when the language changes (Qt retranslates the dialog's own labels).
class Retranslator : public QObject {
 public:
  Retranslator(QFileDialog* dialog, TranslatedText title, TranslatedText filter)
      : QObject(dialog), title_(std::move(title)), filter_(std::move(filter)) {
    dialog->installEventFilter(this);
  }
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::LanguageChange) {
      auto* dialog = static_cast<QFileDialog*>(watched);
      dialog->setWindowTitle(title_());
      const QString filter = filter_();
      if (!filter.isEmpty()) dialog->setNameFilter(filter);
    }
    return false;
  }

 private:
  TranslatedText title_, filter_;
};

QFileDialog* makeFileDialog(QWidget* parent, FileKind kind, const QString& name, TranslatedText title,
                            const QString& folder, TranslatedText filter) {
  auto* dialog = new QFileDialog(parent, title(), folder, filter());
  new Retranslator(dialog, std::move(title), std::move(filter));
  // Room in the list of places for a word longer than "Computer" (Greek: "Υπολογιστής"), and for
  // the list's column titles in every language.
  dialog->resize(840, 480);
  if (auto* splitter = dialog->findChild<QSplitter*>(QStringLiteral("splitter"))) splitter->setSizes({140, 700});
  dialog->setObjectName(name);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  // Qt's own dialog: a desktop portal's native one could be modal behind Qt's back.
  dialog->setOption(QFileDialog::DontUseNativeDialog);
  dialog->setWindowModality(Qt::NonModal);
  QObject::connect(dialog, &QFileDialog::fileSelected, dialog, [kind](const QString& path) { rememberFolder(kind, path); });
  return dialog;
}

}  // namespace

QString startFolder(FileKind kind) {
  const QString remembered = QSettings().value(settingsKey(kind)).toString();
  if (!remembered.isEmpty() && QFileInfo(remembered).isDir()) return remembered;
  const QString documents = QStandardPaths::writableLocation(
      kind == FileKind::Picture ? QStandardPaths::PicturesLocation : QStandardPaths::DocumentsLocation);
  if (!documents.isEmpty() && QFileInfo(documents).isDir()) return documents;
  return QDir::homePath();
}

void rememberFolder(FileKind kind, const QString& path) {
  if (path.isEmpty()) return;
  const QFileInfo info(path);
  QSettings().setValue(settingsKey(kind), info.isDir() ? info.absoluteFilePath() : info.absolutePath());
}

QFileDialog* askOpenPath(QWidget* parent, FileKind kind, TranslatedText title, TranslatedText filter,
                         std::function<void(const QString&)> done) {
  const QString name = QStringLiteral("openDialog_") + kindKey(kind);
  if (QFileDialog* d = existing(parent, name)) {
    d->raise();
    d->activateWindow();
    return d;
  }
  QFileDialog* dialog = makeFileDialog(parent, kind, name, std::move(title), startFolder(kind), std::move(filter));
  dialog->setAcceptMode(QFileDialog::AcceptOpen);
  if (kind == FileKind::Recording) {
    dialog->setFileMode(QFileDialog::Directory);
    dialog->setOption(QFileDialog::ShowDirsOnly);
  } else {
    dialog->setFileMode(QFileDialog::ExistingFile);
  }
  QObject::connect(dialog, &QFileDialog::fileSelected, dialog, [done = std::move(done)](const QString& path) {
    if (!path.isEmpty()) done(path);
  });
  dialog->show();
  return dialog;
}

QFileDialog* askSavePath(QWidget* parent, FileKind kind, TranslatedText title, const QString& suggested,
                         TranslatedText filter, std::function<void(const QString&)> done) {
  const QString name = QStringLiteral("saveDialog_") + kindKey(kind);
  if (QFileDialog* d = existing(parent, name)) {
    d->raise();
    d->activateWindow();
    return d;
  }
  const QFileInfo suggestion(suggested);
  const QString folder = suggestion.isAbsolute() && suggestion.dir().exists() ? suggestion.absolutePath() : startFolder(kind);
  QFileDialog* dialog = makeFileDialog(parent, kind, name, std::move(title), folder, std::move(filter));
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setFileMode(QFileDialog::AnyFile);
  if (!suggested.isEmpty()) dialog->selectFile(suggestion.fileName());
  QObject::connect(dialog, &QFileDialog::fileSelected, dialog, [done = std::move(done)](const QString& path) {
    if (!path.isEmpty()) done(path);
  });
  dialog->show();
  return dialog;
}

QMessageBox* showMessage(QWidget* parent, QMessageBox::Icon icon, const QString& title, const QString& text) {
  auto* box = new QMessageBox(icon, title, text, QMessageBox::Ok, parent);
  box->setObjectName(QStringLiteral("messageBox"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::NonModal);
  box->show();
  return box;
}

QMessageBox* askQuestion(QWidget* parent, const QString& title, const QString& text, QMessageBox::StandardButtons buttons,
                         QMessageBox::StandardButton default_button,
                         std::function<void(QMessageBox::StandardButton)> done) {
  auto* box = new QMessageBox(QMessageBox::Question, title, text, buttons, parent);
  box->setObjectName(QStringLiteral("questionBox"));
  box->setDefaultButton(default_button);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::NonModal);
  QObject::connect(box, &QMessageBox::finished, box, [box, done = std::move(done)](int) {
    QAbstractButton* clicked = box->clickedButton();
    done(clicked ? box->standardButton(clicked) : QMessageBox::Cancel);
  });
  box->show();
  return box;
}

}  // namespace bath
