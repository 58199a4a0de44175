// File ▸ Open example: the example routines that come with the program, listed by their translated
// titles and opened without a file dialog, on Qt's offscreen platform.
#include "widgets/example_routines.h"
#include "widgets/language.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"

#include <QAction>
#include <QDir>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cstdlib>

namespace {
const QString kSourceExamples = QStringLiteral(BATH_TEST_DATA_DIR "/../../data/examples");
}

class ExamplesMenuTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    system_ = std::make_unique<bath::RobotSystem>("sim:box-static", "sim");
    window_ = std::make_unique<bath::MainWindow>(*system_);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() {
    window_.reset();
    system_.reset();
    bath::applyLanguage(QStringLiteral("en"), false);
  }

  void every_example_of_the_source_tree_is_staged_and_has_a_title_in_every_language() {
    const QStringList files = QDir(kSourceExamples).entryList({QStringLiteral("*.bathroutine")}, QDir::Files);
    QVERIFY2(files.size() >= 2, qPrintable(kSourceExamples));
    QCOMPARE(bath::installedExamples().size(), files.size());
    for (const QString& file : files) {
      bath::applyLanguage(QStringLiteral("en"), false);
      const QString english = bath::exampleTitle(file);
      QVERIFY2(!english.isEmpty(), qPrintable(file + QStringLiteral(" has no title in widgets/example_routines.cpp")));
      for (const char* language : {"el", "de", "it"}) {
        bath::applyLanguage(QString::fromLatin1(language), false);
        const QString translated = bath::exampleTitle(file);
        QVERIFY2(!translated.isEmpty() && translated != english,
                 qPrintable(file + QStringLiteral(": no ") + QString::fromLatin1(language) + QStringLiteral(" title")));
      }
    }
    QVERIFY(bath::exampleTitle(QStringLiteral("unknown.bathroutine")).isEmpty());
  }

  void the_submenu_lists_the_examples_by_title_and_opens_one_as_a_new_routine() {
    auto* menu = window_->findChild<QMenu*>(QStringLiteral("examplesMenu"));
    QVERIFY(menu);
    QVERIFY(menu->isEnabled());
    QStringList titles;
    QAction* sensitive = nullptr;
    for (QAction* a : menu->actions()) {
      titles << a->text();
      if (a->text() == QStringLiteral("Back with a sensitive area")) sensitive = a;
    }
    QVERIFY2(titles.contains(QStringLiteral("Back with waves")), qPrintable(titles.join(QStringLiteral(", "))));
    QVERIFY(sensitive);
    sensitive->trigger();
    QCOMPARE(window_->routine().region_preset, QStringLiteral("back"));
    QCOMPARE(window_->routine().path_name, QStringLiteral("sinusoid"));
    QCOMPARE(window_->routine().sensitive_areas.size(), 1);
    // Opened as a new routine: Save must ask where, never write into the installed examples.
    QVERIFY(window_->routinePath().isEmpty());
    QVERIFY(window_->undoStack()->isClean());
  }

  void the_submenu_follows_the_language() {
    bath::applyLanguage(QStringLiteral("de"), false);
    // The menus are rebuilt on the language change; the menu bar's File menu is then the new one.
    QTRY_COMPARE(window_->menuBar()->actions().front()->text(), QStringLiteral("&Datei"));
    QMenu* examples = nullptr;
    for (QAction* a : window_->menuBar()->actions().front()->menu()->actions())
      if (a->menu() && a->menu()->objectName() == QStringLiteral("examplesMenu")) examples = a->menu();
    QVERIFY(examples);
    QStringList titles;
    for (QAction* a : examples->actions()) titles << a->text();
    QVERIFY2(!titles.contains(QStringLiteral("Back with waves")), qPrintable(titles.join(QStringLiteral(", "))));
    QVERIFY(titles.contains(bath::exampleTitle(QStringLiteral("back-waves.bathroutine"))));
  }

  void without_installed_examples_the_submenu_is_disabled_and_says_where_it_looked() {
    QTemporaryDir empty;
    QVERIFY(empty.isValid());
    qputenv("BATH_DATA_DIR", empty.path().toLocal8Bit());
    window_.reset();
    window_ = std::make_unique<bath::MainWindow>(*system_);
    qunsetenv("BATH_DATA_DIR");
    auto* menu = window_->findChild<QMenu*>(QStringLiteral("examplesMenu"));
    QVERIFY(menu);
    QVERIFY(!menu->isEnabled());
    QVERIFY(menu->actions().isEmpty());
    QVERIFY2(menu->menuAction()->toolTip().contains(empty.path()), qPrintable(menu->menuAction()->toolTip()));
  }

 private:
  std::unique_ptr<bath::RobotSystem> system_;
  std::unique_ptr<bath::MainWindow> window_;
};

QTEST_MAIN(ExamplesMenuTest)
#include "examples_menu_test.moc"
