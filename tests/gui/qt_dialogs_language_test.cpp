// Qt's own file dialog in the carer's language: its labels and buttons come from Qt's translations
// (qtbase_<lang>.qm, which Debian has for German and Italian, not Greek) or, for Greek, from the
// program's own (translations/qt_dialogs_el.ts); and a dialog left open while the language changes
// takes the new language's title and file filter. On Qt's offscreen platform.
#include "widgets/dialogs.h"
#include "widgets/language.h"
#include "widgets/main_window.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLibraryInfo>
#include <QPushButton>
#include <QtTest>

namespace {

QString lookInText(QFileDialog* dialog) {
  auto* label = dialog->findChild<QLabel*>(QStringLiteral("lookInLabel"));
  return label ? label->text() : QString();
}

QString cancelText(QFileDialog* dialog) {
  auto* box = dialog->findChild<QDialogButtonBox*>(QStringLiteral("buttonBox"));
  QPushButton* cancel = box ? box->button(QDialogButtonBox::Cancel) : nullptr;
  return cancel ? cancel->text() : QString();
}

bool qtHasTranslation(const QString& language) {
  return QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_") + language +
                       QStringLiteral(".qm"));
}

}  // namespace

class QtDialogsLanguageTest : public QObject {
  Q_OBJECT
 private slots:
  void cleanup() {
    for (QFileDialog* d : parent_.findChildren<QFileDialog*>()) delete d;
    bath::applyLanguage(QStringLiteral("en"), false);
  }

  void the_file_dialog_speaks_greek_german_and_italian() {
    bath::applyLanguage(QStringLiteral("en"), false);
    QFileDialog* english = open();
    const QString look_in = lookInText(english), cancel = cancelText(english);
    QCOMPARE(look_in, QStringLiteral("Look in:"));
    QVERIFY(cancel.contains(QStringLiteral("Cancel")));
    delete english;
    for (const char* code : {"el", "de", "it"}) {
      const QString language = QString::fromLatin1(code);
      // Greek is the program's own translation and always there; German and Italian are Qt's.
      if (language != QStringLiteral("el") && !qtHasTranslation(language)) continue;
      bath::applyLanguage(language, false);
      QFileDialog* dialog = open();
      QVERIFY2(lookInText(dialog) != look_in, qPrintable(language + QStringLiteral(": ") + lookInText(dialog)));
      QVERIFY2(cancelText(dialog) != cancel, qPrintable(language + QStringLiteral(": ") + cancelText(dialog)));
      if (language == QStringLiteral("el")) {
        QCOMPARE(lookInText(dialog), QStringLiteral("Αναζήτηση σε:"));
        QCOMPARE(cancelText(dialog), QStringLiteral("Ακύρωση"));
      }
      delete dialog;
    }
  }

  void a_dialog_left_open_takes_the_new_language() {
    bath::applyLanguage(QStringLiteral("el"), false);
    QFileDialog* dialog = open();
    const QString greek_title = dialog->windowTitle();
    QCOMPARE(greek_title, bath::MainWindow::tr("Open routine"));
    QVERIFY(greek_title != QStringLiteral("Open routine"));
    QVERIFY(dialog->nameFilters().join(QString()).contains(QStringLiteral(".bathroutine")));
    bath::applyLanguage(QStringLiteral("de"), false);
    QApplication::processEvents();
    QCOMPARE(dialog->windowTitle(), bath::MainWindow::tr("Open routine"));
    QVERIFY(dialog->windowTitle() != greek_title);
    QCOMPARE(dialog->nameFilters().value(0), bath::MainWindow::tr("Washing routines (*.bathroutine *.json)"));
    QCOMPARE(lookInText(dialog), qtHasTranslation(QStringLiteral("de")) ? QStringLiteral("Suchen in:")
                                                                        : QStringLiteral("Look in:"));
  }

 private:
  QFileDialog* open() {
    QFileDialog* dialog = bath::askOpenPath(
        &parent_, bath::FileKind::Routine, [] { return bath::MainWindow::tr("Open routine"); },
        [] { return bath::MainWindow::tr("Washing routines (*.bathroutine *.json)"); }, [](const QString&) {});
    [&] { QVERIFY(dialog); }();
    return dialog;
  }

  QWidget parent_;
};

QTEST_MAIN(QtDialogsLanguageTest)
#include "qt_dialogs_language_test.moc"
