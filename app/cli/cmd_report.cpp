// `bathassist-cli report`: the Table I report of one recorded session (any session whose samples
// carry ground truth: simulated cameras), its events, and a per-sample CSV for further analysis.
#include "cli/command.h"
#include "devices/session_export.h"
#include "devices/session_reader.h"
#include "devices/session_store.h"

#include <iostream>

namespace bath::cli {
namespace {

CommandSpec reportSpec() {
  return CommandSpec("report", "Table I report and CSV export of a recorded session")
      .describe("Prints the Table I report of one recorded session and its events; optionally its samples as CSV.")
      .integer("session", "ID", Range::atLeast(1), "the session (see `bathassist-cli sessions`)")
      .required()
      .text("db", "FILE", "sessions database (default $BATH_SESSIONS_DB, else ~/.local/share/bathassist/sessions.db)")
      .files()
      .text("csv", "FILE", "write every sample with its Euler angles and errors as CSV")
      .files()
      .footnote(
          "CSV columns: seq,t_s,frame,path_fraction,state, ref_{x,y,z,qx,qy,qz,qw}, exe_{...}, truth_{nx,ny,nz,px,py,pz},\n"
          "distance_m, {roll,pitch,yaw}_ref_deg, {roll,pitch,yaw}_truth_deg, {roll,pitch,yaw}_err_deg (empty = unknown).");
}

int runReport(const ParsedArgs& args) {
  const std::string db = args.text("db", defaultSessionDbPath()), csv_path = args.text("csv");
  const long long id = args.integer("session", 0);
  const bool want_csv = args.has("csv");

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

const Registrar kReg{"report", &reportSpec, &runReport};

}  // namespace
}  // namespace bath::cli
