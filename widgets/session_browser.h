// The session browser (File ▸ Sessions…): the sessions recorded in the database, the events of the
// selected one, and Replay (into the plots and the 3-D view; never the engine or the arm), Export
// CSV… (the CSV of `bathassist-cli report --csv`) and Report (Table I, the text of
// `bathassist-cli report`).
#pragma once

#include "devices/session_records.h"

#include <QDialog>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;
class QTabWidget;

namespace bath {

class SessionReader;

class SessionBrowser : public QDialog {
  Q_OBJECT
 public:
  explicit SessionBrowser(const QString& db_path, QWidget* parent = nullptr);

  // Reads the database again; false (and a sentence in the window) when it cannot be read.
  // `active_session` (0 = none) is being recorded now: shown as such, not as ended by a crash.
  bool refresh(std::int64_t active_session);
  bool refresh() { return refresh(active_source_ ? active_source_() : active_); }
  // Where the browser asks, on its own refreshes, which session is being recorded now.
  void setActiveSessionSource(std::function<std::int64_t()> source) { active_source_ = std::move(source); }
  // How often the browser looks whether the database changed, while it is shown.
  static constexpr int kWatch_ms = 1500;
  // Selects a session by id; false when it is not listed.
  bool selectSession(std::int64_t id);
  std::int64_t selectedSession() const;
  // What the buttons do, callable without their file dialog: false with a sentence in the window.
  bool exportCsv(const QString& path);
  bool showReport();
  bool replay();

  QTableWidget* sessionsTable() const { return sessions_; }
  QTableWidget* eventsTable() const { return events_; }
  QString reportText() const;
  QString message() const;

  // The "how it ended" text of a session, as the table shows it.
  static QString endText(const SessionInfo& info, std::int64_t active_session);

 signals:
  void replayRequested(const QString& title, const std::vector<bath::SessionSample>& samples);

 private:
  // The selected session's id and its database opened for reading into *reader (null with *error
  // when the file cannot be opened); 0, after asking the user to choose one, when none is selected.
  std::int64_t openSelected(std::unique_ptr<SessionReader>* reader, std::string* error);
  // The selected session's events; a new selection also clears the report and shows the events tab.
  void showEvents(bool new_selection);
  // Size and time of the database and its write-ahead log: changes whenever a run writes.
  QString databaseStamp() const;
  void say(const QString& text, bool problem);
  void updateButtons();

  QString db_path_;
  std::int64_t active_ = 0;
  std::function<std::int64_t()> active_source_;
  QString stamp_;
  std::vector<SessionInfo> infos_;
  QTableWidget* sessions_ = nullptr;
  QTableWidget* events_ = nullptr;
  QPlainTextEdit* report_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QLabel* message_ = nullptr;
  QPushButton* replay_button_ = nullptr;
  QPushButton* export_button_ = nullptr;
  QPushButton* report_button_ = nullptr;
};

}  // namespace bath
