// The GUI's command line: one table of QCommandLineOptions, checked as strictly as bathassist-cli's
// (unknown options with a suggestion, stray words, repeats, empty values, --arm outside sim|dds
// are refused in one line before any device is opened).
#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QList>
#include <QString>
#include <QStringList>

namespace bath {

struct GuiOptions {
  QString camera = QStringLiteral("sim:back");
  QString arm = QStringLiteral("sim");
  QString screenshot;  // empty: none
  QString routine;     // empty: none
  bool start = false;
  bool sessions = false;
  // Picture options: docks to open at start (any of plots, layers, sessions), and a language for
  // this run only ("" = the saved one), so a picture of any state can be taken headless.
  QStringList show;
  QString language;
};

enum class GuiParse { Run, Help, Version, Refused };

// Every option the GUI accepts (without --help and --version, which the parser adds).
QList<QCommandLineOption> guiOptionTable();

// Parses `arguments` (argv, program name first). Help/Version: the text to print is in *message;
// Refused: *message is the one line "bathassist: ..."; Run: *options holds the values.
GuiParse parseGuiCommandLine(const QStringList& arguments, GuiOptions* options, QString* message);

}  // namespace bath
