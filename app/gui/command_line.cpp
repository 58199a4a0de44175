// The GUI's options. QCommandLineParser splits and recognises them; what it lets through (stray
// words, a second --camera, an empty value) and its own messages ("Unknown option 'camra'.") are
// turned into the same refusals as bathassist-cli's.
#include "gui/command_line.h"

#include "common/closest_name.h"

#include <QCoreApplication>
#include <QObject>

#include <string>
#include <vector>

namespace bath {

QList<QCommandLineOption> guiOptionTable() {
  return {
      QCommandLineOption(QStringLiteral("camera"), QObject::tr("Camera to open (default: sim:back)."),
                         QStringLiteral("SPEC"), QStringLiteral("sim:back")),
      QCommandLineOption(QStringLiteral("arm"), QObject::tr("Arm to drive: sim or dds (default: sim)."),
                         QStringLiteral("SPEC"), QStringLiteral("sim")),
      QCommandLineOption(QStringLiteral("screenshot"),
                         QObject::tr("Save a picture of the window to FILE after a few seconds, then quit."),
                         QStringLiteral("FILE")),
      QCommandLineOption(QStringLiteral("routine"), QObject::tr("Open the routine FILE at start."),
                         QStringLiteral("FILE")),
      QCommandLineOption(
          QStringLiteral("start"),
          QObject::tr("Start the routine as soon as the camera, the arm and the body area are ready (as pressing Start).")),
      QCommandLineOption(QStringLiteral("sessions"),
                         QObject::tr("Open the browser of recorded sessions (File ▸ Sessions…) at start.")),
      QCommandLineOption(QStringLiteral("show"),
                         QObject::tr("Open these docks and windows at start: plots, layers, sessions (comma-separated)."),
                         QStringLiteral("LIST")),
      QCommandLineOption(QStringLiteral("language"), QObject::tr("Use this language for this run only: en, el, de or it."),
                         QStringLiteral("CODE")),
  };
}

namespace {

QString refusal(const QString& text) { return QStringLiteral("bathassist: ") + text; }

// The option Qt's message is about: "Missing value after '--camera'." -> "--camera".
QString quotedName(const QString& qt_message) {
  const qsizetype a = qt_message.indexOf(QLatin1Char('\''));
  const qsizetype b = qt_message.lastIndexOf(QLatin1Char('\''));
  return a >= 0 && b > a ? qt_message.mid(a + 1, b - a - 1) : QString();
}

}  // namespace

GuiParse parseGuiCommandLine(const QStringList& arguments, GuiOptions* options, QString* message) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QObject::tr("Plans washing paths on live depth data for an assistive bath robot."));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version = parser.addVersionOption();
  const QList<QCommandLineOption> table = guiOptionTable();
  for (const QCommandLineOption& o : table) parser.addOption(o);
  std::vector<std::string> names{"--help", "--version"};
  for (const QCommandLineOption& o : table) names.push_back("--" + o.names().front().toStdString());

  if (!parser.parse(arguments)) {
    const QStringList unknown = parser.unknownOptionNames();
    if (!unknown.isEmpty()) {
      const QString name = (unknown.front().size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + unknown.front();
      const std::string near = closestName(name.toStdString(), names);
      *message = refusal(QStringLiteral("unknown option %1; %2")
                             .arg(name, near.empty() ? QStringLiteral("see --help")
                                                     : QStringLiteral("did you mean %1?").arg(QString::fromStdString(near))));
      return GuiParse::Refused;
    }
    const QString name = quotedName(parser.errorText());
    if (parser.errorText().startsWith(QLatin1String("Missing value")) && !name.isEmpty()) {
      *message = refusal(QStringLiteral("%1 needs a value").arg(name));
    } else if (parser.errorText().startsWith(QLatin1String("Unexpected value")) && !name.isEmpty()) {
      *message = refusal(QStringLiteral("%1 takes no value").arg(name));
    } else {
      *message = refusal(parser.errorText().simplified());
    }
    return GuiParse::Refused;
  }
  // Qt's --help-all (its own options too) has no text accessor: Qt prints it and exits 0.
  if (parser.isSet(QStringLiteral("help-all"))) parser.process(arguments);
  if (parser.isSet(help)) {
    *message = parser.helpText();
    return GuiParse::Help;
  }
  if (parser.isSet(version)) {
    *message = QCoreApplication::applicationName() + QLatin1Char(' ') + QCoreApplication::applicationVersion();
    return GuiParse::Version;
  }
  if (!parser.positionalArguments().isEmpty()) {
    *message = refusal(QStringLiteral("unexpected argument \"%1\" (bathassist takes only options; see --help)")
                           .arg(parser.positionalArguments().front()));
    return GuiParse::Refused;
  }
  for (const QCommandLineOption& o : table) {
    const QString flag = QStringLiteral("--") + o.names().front();
    // optionNames() lists every occurrence; values() would also count the default of an option not given.
    const qsizetype times = parser.optionNames().count(o.names().front());
    if (times > 1) {
      *message = refusal(QStringLiteral("%1 given %2 times; it may be given once").arg(flag).arg(times));
      return GuiParse::Refused;
    }
    if (!o.valueName().isEmpty() && parser.isSet(o) && parser.value(o).isEmpty()) {
      *message = refusal(QStringLiteral("%1: empty value (expected %2)").arg(flag, o.valueName()));
      return GuiParse::Refused;
    }
  }
  const QCommandLineOption& arm = table[1];
  if (parser.value(arm) != QLatin1String("sim") && parser.value(arm) != QLatin1String("dds")) {
    const std::string near = closestName(parser.value(arm).toStdString(), {"sim", "dds"});
    *message = refusal(QStringLiteral("--arm %1: not one of sim, dds%2")
                           .arg(parser.value(arm),
                                near.empty() ? QString() : QStringLiteral("; did you mean %1?").arg(QString::fromStdString(near))));
    return GuiParse::Refused;
  }
  options->camera = parser.value(table[0]);
  options->arm = parser.value(arm);
  options->screenshot = parser.value(table[2]);
  options->routine = parser.value(table[3]);
  options->start = parser.isSet(table[4]);
  options->sessions = parser.isSet(table[5]);
  if (parser.isSet(table[6])) {
    for (QString name : parser.value(table[6]).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      name = name.trimmed();
      if (name != QLatin1String("plots") && name != QLatin1String("layers") && name != QLatin1String("sessions")) {
        const std::string near = closestName(name.toStdString(), {"plots", "layers", "sessions"});
        *message = refusal(QStringLiteral("--show %1: \"%2\" is not one of plots, layers, sessions%3")
                               .arg(parser.value(table[6]), name,
                                    near.empty() ? QString()
                                                 : QStringLiteral("; did you mean %1?").arg(QString::fromStdString(near))));
        return GuiParse::Refused;
      }
      options->show << name;
    }
  }
  if (parser.isSet(table[7])) {
    const QString code = parser.value(table[7]);
    if (code != QLatin1String("en") && code != QLatin1String("el") && code != QLatin1String("de") &&
        code != QLatin1String("it")) {
      *message = refusal(QStringLiteral("--language %1: not one of en, el, de, it").arg(code));
      return GuiParse::Refused;
    }
    options->language = code;
  }
  return GuiParse::Run;
}

}  // namespace bath
