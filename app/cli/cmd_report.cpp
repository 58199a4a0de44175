// `bathassist-cli report`: the Table I report of one recorded session (any session whose samples
// carry ground truth: simulated cameras), its events, and a per-sample CSV for further analysis.
#include "cli/command.h"
#include "devices/session_export.h"
#include "devices/session_reader.h"
#include "devices/session_store.h"

#include <iostream>

namespace bath::cli {
namespace {

constexpr const char* kUsage =
    "usage: bathassist-cli report --session ID [--db FILE] [--csv FILE]\n"
    "  --session ID  the session (see `bathassist-cli sessions`)\n"
    "  --db FILE     sessions database (default $BATH_SESSIONS_DB, else ~/.local/share/bathassist/sessions.db)\n"
    "  --csv FILE    write every sample with its Euler angles and errors as CSV\n"
    "CSV columns: seq,t_s,frame,path_fraction,state, ref_{x,y,z,qx,qy,qz,qw}, exe_{...}, truth_{nx,ny,nz,px,py,pz},\n"
    "distance_m, {roll,pitch,yaw}_ref_deg, {roll,pitch,yaw}_truth_deg, {roll,pitch,yaw}_err_deg (empty = unknown).\n";

int runReport(const Args& args) {
  if (hasFlag(args, "help")) {
    std::cout << kUsage;
    return 0;
  }
  std::string db = defaultSessionDbPath(), text, csv_path;
  optionValue(args, "db", &db);
  if (!optionValue(args, "session", &text)) return fail("report", "--session ID is required (see --help)");
  long id = 0;
  if (!parseInt(text, "--session", &id)) return 2;
  if (id < 1) return fail("report", "--session must be a positive session id");
  const bool want_csv = optionValue(args, "csv", &csv_path);

  std::string error;
  auto reader = SessionReader::open(db, &error);
  if (!reader) return fail("report", "--db: " + error);
  const auto info = reader->session(id, &error);
  if (!info) return fail("report", "--session " + std::to_string(id) + ": " + error);
  const auto samples = reader->samples(id, &error);
  if (!error.empty()) return fail("report", error);
  const auto events = reader->events(id, &error);
  if (!error.empty()) return fail("report", error);

  std::string csv_line;
  if (want_csv) {
    if (!writeSessionCsv(csv_path, samples, &error)) return fail("report", "--csv " + error);
    csv_line = "wrote " + std::to_string(samples.size()) + " samples to " + csv_path;
  }
  std::cout << sessionReportText(*info, samples, events, csv_line);
  return 0;
}

const Registrar kReg{"report", "Table I report and CSV export of a recorded session", &runReport};

}  // namespace
}  // namespace bath::cli
