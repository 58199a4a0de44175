// The main window on a 1280×800 laptop screen with a 20 px panel (1280×780 free), on Qt's offscreen
// platform given that screen: every combination of docks, in every language, fits without growing the
// window; STOP stays whole in the bottom-right corner, in the same place; no chart title, axis title
// or tick label is cut short; the carer's panel keeps its width. The texts at run time are translated
// (composed sentences, device names) and their numbers use the language's decimal comma.
#include "widgets/cloud_view.h"
#include "widgets/language.h"
#include "widgets/main_window.h"
#include "widgets/plots_panel.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"

#include <QChart>
#include <QChartView>
#include <QDockWidget>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QLabel>
#include <QLayout>
#include <QProcess>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

namespace {

constexpr int kScreenWidth_px = 1280;
constexpr int kFreeHeight_px = 780;  // 800 less a 20 px panel
// A window manager's title bar is not simulated offscreen: the window must leave this much for one.
constexpr int kTitleBar_px = 32;

const QStringList kLanguages = {QStringLiteral("en"), QStringLiteral("el"), QStringLiteral("de"), QStringLiteral("it")};
const QList<QStringList> kDockCombinations = {
    {}, {QStringLiteral("plots")}, {QStringLiteral("layers")}, {QStringLiteral("plots"), QStringLiteral("layers")},
    {QStringLiteral("layers"), QStringLiteral("plots")}};

void settle(QWidget* window) {
  for (int i = 0; i < 5; ++i) {
    QApplication::processEvents();
    if (window->layout()) window->layout()->activate();
    QTest::qWait(20);
  }
}

// Every text a chart draws: title, axis titles, tick labels, legend. QtCharts shortens what does not
// fit with "...".
QStringList chartTexts(QChartView* view) {
  QStringList texts;
  for (QGraphicsItem* item : view->scene()->items()) {
    if (!item->isVisible()) continue;
    if (auto* text = dynamic_cast<QGraphicsTextItem*>(item)) texts << text->toPlainText();
    if (auto* simple = dynamic_cast<QGraphicsSimpleTextItem*>(item)) texts << simple->text();
  }
  return texts;
}

bool elided(const QString& text) { return text.contains(QStringLiteral("...")) || text.contains(QChar(0x2026)); }

// What is wrong with the window as it is now, one sentence per problem (empty: nothing).
QStringList layoutProblems(bath::MainWindow& window, const QRect& stop_before) {
  QStringList problems;
  const QRect free(0, 0, kScreenWidth_px, kFreeHeight_px);
  if (!free.contains(window.frameGeometry()))
    problems << QStringLiteral("frame %1,%2 %3x%4 is not inside 1280x780")
                    .arg(window.frameGeometry().x())
                    .arg(window.frameGeometry().y())
                    .arg(window.frameGeometry().width())
                    .arg(window.frameGeometry().height());
  const QSize least = window.minimumSizeHint().expandedTo(window.minimumSize());
  if (least.width() > kScreenWidth_px || least.height() + kTitleBar_px > kFreeHeight_px)
    problems << QStringLiteral("the window needs at least %1x%2 (+%3 title bar)")
                    .arg(least.width())
                    .arg(least.height())
                    .arg(kTitleBar_px);
  QPushButton* stop = window.stopButton();
  const QRect stop_rect(stop->mapTo(&window, QPoint(0, 0)), stop->size());
  if (!stop->isVisible() || !window.rect().contains(stop_rect))
    problems << QStringLiteral("STOP (%1,%2 %3x%4) is not whole inside the window")
                    .arg(stop_rect.x())
                    .arg(stop_rect.y())
                    .arg(stop_rect.width())
                    .arg(stop_rect.height());
  const int status_h = window.statusBar()->isVisible() ? window.statusBar()->height() : 0;
  if (window.width() - stop_rect.right() > 40 || window.height() - status_h - stop_rect.bottom() > 40)
    problems << QStringLiteral("STOP is not in the bottom-right corner");
  if (stop_before.isValid() && stop_rect != stop_before) problems << QStringLiteral("STOP moved");
  if (window.plotsDock()->isVisible()) {
    for (QChartView* view : window.plotsPanel()->findChildren<QChartView*>()) {
      if (!view->isVisible()) continue;
      for (const QString& text : chartTexts(view))
        if (elided(text)) problems << QStringLiteral("chart text cut short: \"%1\"").arg(text);
    }
  }
  auto* scroll = window.findChild<QScrollArea*>(QStringLiteral("routineScroll"));
  if (!scroll || scroll->width() != bath::MainWindow::kLeftPanelWidth_px)
    problems << QStringLiteral("the left panel is %1 px wide").arg(scroll ? scroll->width() : -1);
  else if (window.routinePanel()->minimumSizeHint().width() > scroll->viewport()->width())
    problems << QStringLiteral("the left panel's content needs %1 px of %2")
                    .arg(window.routinePanel()->minimumSizeHint().width())
                    .arg(scroll->viewport()->width());
  return problems;
}

}  // namespace

class LayoutFitTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    QSettings settings;
    settings.clear();  // a first start: no geometry, no docks remembered
  }
  void cleanup() { bath::applyLanguage(QStringLiteral("en"), false); }

  void every_dock_combination_fits_in_every_language() {
    for (const QString& language : kLanguages) {
      bath::applyLanguage(language, false);
      bath::RobotSystem system("sim:box-static", "sim");
      bath::MainWindow window(system);
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      settle(&window);
      QRect stop_first;
      for (const QStringList& docks : kDockCombinations) {
        window.showDocks(docks);
        settle(&window);
        const QStringList problems = layoutProblems(window, stop_first);
        QVERIFY2(problems.isEmpty(), qPrintable(QStringLiteral("%1, docks [%2]: %3")
                                                    .arg(language, docks.join(QLatin1Char(',')),
                                                         problems.join(QStringLiteral("; ")))));
        if (!stop_first.isValid())
          stop_first = QRect(window.stopButton()->mapTo(&window, QPoint(0, 0)), window.stopButton()->size());
        // Both docks share the right edge as tabs: opening the second never takes more width.
        if (docks.size() == 2) QVERIFY(!window.tabifiedDockWidgets(window.plotsDock()).isEmpty());
      }
    }
  }

  void the_checks_catch_a_window_that_does_not_fit() {
    // The same checks on a window made to break them: they must say so.
    bath::RobotSystem system("sim:box-static", "sim");
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.showDocks({QStringLiteral("plots")});
    settle(&window);
    QVERIFY(layoutProblems(window, QRect()).isEmpty());
    window.plotsPanel()->findChildren<QChartView*>().front()->chart()->setTitle(
        QStringLiteral("A title far too long to be shown whole in a chart of four hundred and twenty pixels"));
    settle(&window);
    QVERIFY(layoutProblems(window, QRect()).join(' ').contains(QStringLiteral("cut short")));
    window.plotsPanel()->setMinimumWidth(1100);
    settle(&window);
    QVERIFY(layoutProblems(window, QRect()).join(' ').contains(QStringLiteral("1280x780")));
    QVERIFY(!layoutProblems(window, QRect(0, 0, 10, 10)).filter(QStringLiteral("STOP moved")).isEmpty());
  }

  void the_layout_is_remembered() {
    {
      bath::RobotSystem system("sim:box-static", "sim");
      bath::MainWindow window(system);
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      window.showDocks({QStringLiteral("layers")});
      window.resize(1100, 700);
      settle(&window);
      window.close();
    }
    bath::RobotSystem system("sim:box-static", "sim");
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    settle(&window);
    QCOMPARE(window.size(), QSize(1100, 700));
    QVERIFY(window.viewLayersDock()->isVisible());
    QVERIFY(!window.plotsDock()->isVisible());
  }

  void the_program_takes_a_picture_with_the_docks_and_language_asked_for() {
    QTemporaryDir dir;
    const QString picture = dir.filePath(QStringLiteral("window.png"));
    QProcess program;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("HOME"), dir.path());  // its own settings, not this test's
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    program.setProcessEnvironment(env);
    program.start(QStringLiteral(BATH_GUI_PATH),
                  {QStringLiteral("--camera"), QStringLiteral("sim:box-static"), QStringLiteral("--show"),
                   QStringLiteral("plots,layers"), QStringLiteral("--language"), QStringLiteral("de"),
                   QStringLiteral("--screenshot"), picture});
    QVERIFY(program.waitForFinished(60000));
    QCOMPARE(program.exitCode(), 0);
    const QImage image(picture);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() >= 1000);  // the window with the plots dock beside the views

    // A dock or a language it does not know is refused in one line, before any window opens.
    for (const QStringList& bad : {QStringList{QStringLiteral("--show"), QStringLiteral("plots,graphs")},
                                   QStringList{QStringLiteral("--language"), QStringLiteral("fr")}}) {
      program.start(QStringLiteral(BATH_GUI_PATH), bad);
      QVERIFY(program.waitForFinished(30000));
      QCOMPARE(program.exitCode(), 2);
      const QString said = QString::fromLocal8Bit(program.readAllStandardError());
      QVERIFY2(said.contains(bad.front() + QLatin1Char(' ') + bad.back()), qPrintable(said));
    }
  }

  void texts_at_run_time_are_in_the_chosen_language() {
    bath::applyLanguage(QStringLiteral("de"), false);
    bath::RobotSystem system("sim:back", "sim");
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* region = window.findChild<QLabel*>(QStringLiteral("regionSummary"));
    QVERIFY(region);
    // The composed sentence is the German one, with the region's German name and decimal commas.
    QTRY_VERIFY_WITH_TIMEOUT(region->text().startsWith(QStringLiteral("Bereich „Rücken“ gefunden")), 15000);
    QVERIFY2(QRegularExpression(QStringLiteral("\\d,\\d\\d–\\d,\\d\\d m")).match(region->text()).hasMatch(),
             qPrintable(region->text()));
    auto* arm = window.findChild<QLabel*>(QStringLiteral("armLabel"));
    auto* camera = window.findChild<QLabel*>(QStringLiteral("cameraLabel"));
    QTRY_VERIFY(!arm->text().isEmpty());
    QVERIFY2(!arm->text().contains(QStringLiteral("simulated")), qPrintable(arm->text()));
    QVERIFY2(!camera->text().contains(QStringLiteral("simulated")), qPrintable(camera->text()));
    QVERIFY2(camera->text().contains(QStringLiteral("Person")), qPrintable(camera->text()));
  }
};

int main(int argc, char** argv) {
  // The offscreen platform with the laptop's screen, less its panel.
  QTemporaryDir dir;
  const QString config = dir.filePath(QStringLiteral("screen.json"));
  QFile file(config);
  if (!file.open(QIODevice::WriteOnly)) return 1;
  file.write(QStringLiteral("{\"screens\": [{\"name\": \"laptop\", \"x\": 0, \"y\": 0, \"width\": %1, \"height\": %2,"
                            " \"logicalDpi\": 96, \"logicalBaseDpi\": 96, \"dpr\": 1}]}")
                 .arg(kScreenWidth_px)
                 .arg(kFreeHeight_px)
                 .toUtf8());
  file.close();
  qputenv("QT_QPA_PLATFORM", QByteArray("offscreen:configfile=") + config.toLocal8Bit());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
  QApplication::setApplicationName(QStringLiteral("layout_fit_test"));
  LayoutFitTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "layout_fit_test.moc"
