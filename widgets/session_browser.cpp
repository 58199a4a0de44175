#include "widgets/session_browser.h"

#include "widgets/dialogs.h"
#include "widgets/wash_summary.h"

#include "devices/session_export.h"
#include "devices/session_reader.h"
#include "widgets/routine_panel.h"

#include <QDateTime>
#include <QTimeZone>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace bath {
namespace {

QTableWidgetItem* item(const QString& text, bool right = false) {
  auto* it = new QTableWidgetItem(text);
  it->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  if (right) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return it;
}

QDateTime parseUtc(const std::string& iso) {
  QDateTime t = QDateTime::fromString(QString::fromStdString(iso), Qt::ISODateWithMs);
  t.setTimeZone(QTimeZone::utc());
  return t;
}

// The routine's name from its JSON: the GUI's {"path": {"name": ...}} or the CLI's {"path": "..."};
// a wash of steps ({"steps": [...]}) by its steps' paths, in order ("Waves, Rows").
QString routineName(const std::string& json) {
  const QJsonObject object = QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
  const auto pathOf = [](const QJsonObject& o) {
    const QJsonValue path = o.value(QStringLiteral("path"));
    const QString name = path.isObject() ? path.toObject().value(QStringLiteral("name")).toString() : path.toString();
    // Named as the main window names it (its path buttons), not by the library's key.
    return name.isEmpty() ? QString() : RoutinePanel::pathLabel(name);
  };
  QStringList names;
  if (object.value(QStringLiteral("steps")).isArray()) {
    for (const QJsonValue& step : object.value(QStringLiteral("steps")).toArray())
      if (const QString n = pathOf(step.toObject()); !n.isEmpty()) names << n;
  } else if (const QString n = pathOf(object); !n.isEmpty()) {
    names << n;
  }
  return names.isEmpty() ? QStringLiteral("—") : names.join(QStringLiteral(", "));
}

QString eventKindText(SessionEventKind kind) {
  switch (kind) {
    case SessionEventKind::Start: return SessionBrowser::tr("start");
    case SessionEventKind::Stop: return SessionBrowser::tr("stop");
    case SessionEventKind::Halt: return SessionBrowser::tr("halt");
    case SessionEventKind::Fault: return SessionBrowser::tr("fault");
    case SessionEventKind::Note: return SessionBrowser::tr("note");
    case SessionEventKind::None: break;
  }
  return QString();
}

}  // namespace

SessionBrowser::SessionBrowser(const QString& db_path, QWidget* parent) : QDialog(parent), db_path_(db_path) {
  setObjectName(QStringLiteral("sessionBrowser"));
  setWindowTitle(tr("Recorded sessions"));
  auto* layout = new QVBoxLayout(this);
  auto* where = new QLabel(tr("Sessions in %1").arg(db_path), this);
  where->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(where);

  auto* splitter = new QSplitter(Qt::Vertical, this);
  sessions_ = new QTableWidget(0, 9, splitter);
  sessions_->setObjectName(QStringLiteral("sessionsTable"));
  sessions_->setHorizontalHeaderLabels({tr("Session"), tr("Started"), tr("Duration"), tr("Camera"), tr("Arm"),
                                        tr("Routine"), tr("Samples"), tr("Events"), tr("How it ended")});
  sessions_->setSelectionBehavior(QAbstractItemView::SelectRows);
  sessions_->setSelectionMode(QAbstractItemView::SingleSelection);
  sessions_->verticalHeader()->hide();
  sessions_->horizontalHeader()->setStretchLastSection(true);
  connect(sessions_, &QTableWidget::itemSelectionChanged, this, [this] {
    showEvents(true);
    updateButtons();
  });

  tabs_ = new QTabWidget(splitter);
  events_ = new QTableWidget(0, 3, tabs_);
  events_->setObjectName(QStringLiteral("eventsTable"));
  events_->setHorizontalHeaderLabels({tr("Time (s)"), tr("Event"), tr("Reason")});
  events_->verticalHeader()->hide();
  events_->horizontalHeader()->setStretchLastSection(true);
  tabs_->addTab(events_, tr("Events"));
  report_ = new QPlainTextEdit(tabs_);
  report_->setObjectName(QStringLiteral("reportText"));
  report_->setReadOnly(true);
  report_->setLineWrapMode(QPlainTextEdit::NoWrap);
  report_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  tabs_->addTab(report_, tr("Report"));
  splitter->addWidget(sessions_);
  splitter->addWidget(tabs_);
  layout->addWidget(splitter, 1);

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("browserMessage"));
  message_->setWordWrap(true);
  layout->addWidget(message_);

  auto* buttons = new QHBoxLayout();
  auto* refresh_button = new QPushButton(tr("Refresh"), this);
  connect(refresh_button, &QPushButton::clicked, this, [this] { refresh(); });
  replay_button_ = new QPushButton(tr("Replay"), this);
  replay_button_->setObjectName(QStringLiteral("replayButton"));
  replay_button_->setToolTip(tr("Show the session in the plots and the 3-D view. The arm does not move."));
  connect(replay_button_, &QPushButton::clicked, this, [this] { replay(); });
  export_button_ = new QPushButton(tr("Export CSV…"), this);
  export_button_->setObjectName(QStringLiteral("exportButton"));
  connect(export_button_, &QPushButton::clicked, this, [this] {
    askSavePath(this, FileKind::Csv, [this] { return tr("Export session as CSV"); },
                tr("session-%1.csv").arg(selectedSession()), [this] { return tr("CSV files (*.csv)"); }, [this](const QString& path) { exportCsv(path); });
  });
  report_button_ = new QPushButton(tr("Report"), this);
  report_button_->setObjectName(QStringLiteral("reportButton"));
  report_button_->setToolTip(tr("Table I of the paper for this session, when it has ground truth"));
  connect(report_button_, &QPushButton::clicked, this, [this] { showReport(); });
  auto* close_button = new QPushButton(tr("Close"), this);
  connect(close_button, &QPushButton::clicked, this, &QDialog::close);
  buttons->addWidget(refresh_button);
  buttons->addStretch(1);
  buttons->addWidget(replay_button_);
  buttons->addWidget(export_button_);
  buttons->addWidget(report_button_);
  buttons->addWidget(close_button);
  layout->addLayout(buttons);
  resize(980, 600);
  updateButtons();

  // It follows the database by itself while shown: a run that starts, records or ends appears
  // without pressing Refresh (the file's size and time tell whether anything was written).
  auto* watch = new QTimer(this);
  watch->setInterval(kWatch_ms);
  connect(watch, &QTimer::timeout, this, [this] {
    if (!isVisible()) return;
    const std::int64_t active = active_source_ ? active_source_() : active_;
    if (databaseStamp() != stamp_ || active != active_) refresh(active);
  });
  watch->start();
}

QString SessionBrowser::databaseStamp() const {
  QString stamp;
  for (const QString& file : {db_path_, db_path_ + QStringLiteral("-wal")}) {
    const QFileInfo info(file);
    stamp += QString::number(info.exists() ? info.size() : -1) + QLatin1Char('@') +
             QString::number(info.exists() ? info.lastModified().toMSecsSinceEpoch() : 0) + QLatin1Char(';');
  }
  return stamp;
}

QString SessionBrowser::endText(const SessionInfo& info, std::int64_t active_session) {
  if (info.ended_utc.empty())
    return info.id == active_session ? tr("recording now") : tr("did not end (the program stopped)");
  // "completed; washed=… skipped_unseen=…": the word, then what of the path was washed.
  const std::string& reason = info.end_reason;
  const std::string word = reason.substr(0, reason.find(';'));
  QString text = word == "completed" ? tr("completed") : word == "stopped" ? tr("stopped") : QString::fromStdString(word);
  if (WashTally tally; parseTallyFields(reason, &tally)) {
    const QString losses = lossesText(tally, QString());
    text += QStringLiteral(" — ") + progressBarText(tally);
    if (!losses.isEmpty()) text += QStringLiteral(" (") + losses + QLatin1Char(')');
  }
  return text;
}

bool SessionBrowser::refresh(std::int64_t active_session) {
  active_ = active_session;
  stamp_ = databaseStamp();
  const std::int64_t keep = selectedSession();
  // Refilled without signals: the same session stays selected and its tab stays in front.
  const QSignalBlocker block(sessions_);
  sessions_->setRowCount(0);
  infos_.clear();
  std::string error;
  auto reader = SessionReader::open(db_path_.toStdString(), &error);
  if (!reader) {
    events_->setRowCount(0);
    say(tr("No sessions to show: %1").arg(QString::fromStdString(error)), true);
    updateButtons();
    return false;
  }
  infos_ = reader->sessions(&error);
  if (!error.empty()) {
    events_->setRowCount(0);
    say(tr("The sessions could not be read: %1").arg(QString::fromStdString(error)), true);
    updateButtons();
    return false;
  }
  // Newest first.
  std::reverse(infos_.begin(), infos_.end());
  sessions_->setRowCount(static_cast<int>(infos_.size()));
  for (int row = 0; row < static_cast<int>(infos_.size()); ++row) {
    const SessionInfo& s = infos_[static_cast<std::size_t>(row)];
    const QDateTime started = parseUtc(s.started_utc);
    QString duration = QStringLiteral("—");
    if (!s.ended_utc.empty()) {
      const double secs = static_cast<double>(started.msecsTo(parseUtc(s.ended_utc))) / 1000.0;
      duration = secs >= 60.0 ? tr("%1 min %2 s").arg(static_cast<int>(secs) / 60).arg(static_cast<int>(secs) % 60)
                              : tr("%1 s").arg(QLocale().toString(secs, 'f', 1));
    }
    sessions_->setItem(row, 0, item(QString::number(s.id), true));
    sessions_->setItem(row, 1, item(started.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))));
    sessions_->setItem(row, 2, item(duration, true));
    sessions_->setItem(row, 3, item(QString::fromStdString(s.camera_spec)));
    sessions_->setItem(row, 4, item(QString::fromStdString(s.arm_spec)));
    sessions_->setItem(row, 5, item(routineName(s.routine_json)));
    sessions_->setItem(row, 6, item(QLocale().toString(static_cast<qlonglong>(s.sample_count)), true));
    sessions_->setItem(row, 7, item(QLocale().toString(static_cast<qlonglong>(s.event_count)), true));
    sessions_->setItem(row, 8, item(endText(s, active_session)));
  }
  sessions_->resizeColumnsToContents();
  say(infos_.empty() ? tr("No session has been recorded yet. Every run is recorded when it starts.")
                     : tr("%n session(s).", nullptr, static_cast<int>(infos_.size())),
      false);
  const bool kept = keep != 0 && selectSession(keep);
  if (!kept && !infos_.empty()) sessions_->selectRow(0);
  // The kept session's events may have grown (it is being recorded); another's are shown from the start.
  showEvents(!kept);
  updateButtons();
  return true;
}

bool SessionBrowser::selectSession(std::int64_t id) {
  for (int row = 0; row < static_cast<int>(infos_.size()); ++row) {
    if (infos_[static_cast<std::size_t>(row)].id == id) {
      sessions_->selectRow(row);
      return true;
    }
  }
  return false;
}

std::int64_t SessionBrowser::selectedSession() const {
  const auto rows = sessions_->selectionModel() ? sessions_->selectionModel()->selectedRows() : QModelIndexList();
  if (rows.isEmpty()) return 0;
  const int row = rows.front().row();
  return row >= 0 && row < static_cast<int>(infos_.size()) ? infos_[static_cast<std::size_t>(row)].id : 0;
}

void SessionBrowser::showEvents(bool new_selection) {
  events_->setRowCount(0);
  if (new_selection) report_->clear();
  const std::int64_t id = selectedSession();
  if (id == 0) return;
  std::string error;
  auto reader = SessionReader::open(db_path_.toStdString(), &error);
  if (!reader) return say(QString::fromStdString(error), true);
  const auto events = reader->events(id, &error);
  events_->setRowCount(static_cast<int>(events.size()));
  for (int row = 0; row < static_cast<int>(events.size()); ++row) {
    const SessionEvent& e = events[static_cast<std::size_t>(row)];
    events_->setItem(row, 0, item(QLocale().toString(e.t_s, 'f', 2), true));
    events_->setItem(row, 1, item(eventKindText(e.kind)));
    events_->setItem(row, 2, item(QString::fromStdString(e.reason)));
  }
  events_->resizeColumnToContents(0);
  events_->resizeColumnToContents(1);
  if (new_selection) tabs_->setCurrentWidget(events_);
}

std::int64_t SessionBrowser::openSelected(std::unique_ptr<SessionReader>* reader, std::string* error) {
  const std::int64_t id = selectedSession();
  if (id == 0) {
    say(tr("Choose a session first."), true);
    return 0;
  }
  *reader = SessionReader::open(db_path_.toStdString(), error);
  return id;
}

bool SessionBrowser::exportCsv(const QString& path) {
  std::unique_ptr<SessionReader> reader;
  std::string error;
  const std::int64_t id = openSelected(&reader, &error);
  if (id == 0) return false;
  const auto samples = reader ? reader->samples(id, &error) : std::vector<SessionSample>{};
  if (!reader || !error.empty() || !writeSessionCsv(path.toStdString(), samples, &error)) {
    say(tr("The CSV file was not written: %1").arg(QString::fromStdString(error)), true);
    return false;
  }
  say(tr("Wrote %n sample(s) of session %1 to %2.", nullptr, static_cast<int>(samples.size())).arg(id).arg(path), false);
  return true;
}

bool SessionBrowser::showReport() {
  std::unique_ptr<SessionReader> reader;
  std::string error;
  const std::int64_t id = openSelected(&reader, &error);
  if (id == 0) return false;
  const auto info = reader ? reader->session(id, &error) : std::nullopt;
  if (!info) {
    say(tr("The session could not be read: %1").arg(QString::fromStdString(error)), true);
    return false;
  }
  const auto samples = reader->samples(id, &error);
  const auto events = reader->events(id, &error);
  bool has_table = false;
  report_->setPlainText(QString::fromStdString(sessionReportText(*info, samples, events, std::string(), &has_table)));
  tabs_->setCurrentWidget(report_);
  say(has_table ? tr("Table I of session %1 compares its reference poses with the ground truth.").arg(id)
                : tr("Session %1 has no ground truth (a real camera, or no valid pose), so there is no Table I for it.")
                      .arg(id),
      false);
  return has_table;
}

bool SessionBrowser::replay() {
  std::unique_ptr<SessionReader> reader;
  std::string error;
  const std::int64_t id = openSelected(&reader, &error);
  if (id == 0) return false;
  auto samples = reader ? reader->samples(id, &error) : std::vector<SessionSample>{};
  if (!reader || !error.empty()) {
    say(tr("The session could not be read: %1").arg(QString::fromStdString(error)), true);
    return false;
  }
  if (samples.empty()) {
    say(tr("Session %1 has no samples to replay.").arg(id), true);
    return false;
  }
  say(tr("Replaying session %1 in the plots and the 3-D view. The arm does not move.").arg(id), false);
  emit replayRequested(tr("Replay of session %1").arg(id), samples);
  return true;
}

QString SessionBrowser::reportText() const { return report_->toPlainText(); }
QString SessionBrowser::message() const { return message_->text(); }

void SessionBrowser::say(const QString& text, bool problem) {
  message_->setText(text);
  message_->setStyleSheet(problem ? QStringLiteral("color: #b71c1c;") : QString());
}

void SessionBrowser::updateButtons() {
  const bool any = selectedSession() != 0;
  for (QPushButton* b : {replay_button_, export_button_, report_button_}) b->setEnabled(any);
}

}  // namespace bath
