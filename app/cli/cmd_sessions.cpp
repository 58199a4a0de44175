// `bathassist-cli sessions`: lists the sessions recorded in a sessions database.
#include "cli/command.h"
#include "devices/session_reader.h"
#include "devices/session_store.h"

#include <cstdio>
#include <iostream>

namespace bath::cli {
namespace {

CommandSpec sessionsSpec() {
  return CommandSpec("sessions", "list the sessions recorded in a sessions database")
      .describe("Lists the sessions recorded in a sessions database.")
      .text("db", "FILE", "sessions database (default $BATH_SESSIONS_DB, else ~/.local/share/bathassist/sessions.db)")
      .files()
      .footnote(
          "Columns: id, start (UTC), end (UTC, '-' = still recording or the process died), experiment, camera,\n"
          "arm, samples, events, end reason.");
}

int runSessions(const ParsedArgs& args) {
  const std::string db = args.text("db", defaultSessionDbPath());
  std::string error;
  auto reader = SessionReader::open(db, &error);
  if (!reader) return fail("sessions", "--db: " + error);
  const auto sessions = reader->sessions(&error);
  if (!error.empty()) return fail("sessions", error);
  std::printf("%-5s %-24s %-24s %-12s %-16s %-6s %8s %6s  %s\n", "id", "started (UTC)", "ended (UTC)", "experiment",
              "camera", "arm", "samples", "events", "end");
  for (const SessionInfo& s : sessions)
    std::printf("%-5lld %-24s %-24s %-12s %-16s %-6s %8lld %6lld  %s\n", static_cast<long long>(s.id),
                s.started_utc.c_str(), s.ended_utc.empty() ? "-" : s.ended_utc.c_str(), s.experiment.c_str(),
                s.camera_spec.c_str(), s.arm_spec.c_str(), static_cast<long long>(s.sample_count),
                static_cast<long long>(s.event_count), s.end_reason.empty() ? "-" : s.end_reason.c_str());
  std::printf("%zu session(s) in %s\n", sessions.size(), db.c_str());
  return 0;
}

const Registrar kReg{"sessions", &sessionsSpec, &runSessions};

}  // namespace
}  // namespace bath::cli
