// The session browser (File ▸ Sessions…): the sessions recorded in the database, the events of the
// selected one, and Replay (into the plots and the 3-D view; never the engine or the arm), Export
// CSV… (the CSV of `bathassist-cli report --csv`) and Report (Table I, the text of
// `bathassist-cli report`).
#pragma once

#include "devices/session_records.h"

#include <QDialog>

#include <cstdint>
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
  bool refresh() { return refresh(active_); }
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
  void showEvents();
  void say(const QString& text, bool problem);
  void updateButtons();

  QString db_path_;
  std::int64_t active_ = 0;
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
