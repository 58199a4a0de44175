// `bathassist-cli report`: the Table I report of one recorded session (any session whose samples
// carry ground truth: simulated cameras), its events, and a per-sample CSV for further analysis.
#include "cli/command.h"
#include "devices/session_reader.h"
#include "devices/session_store.h"
#include "engine/table_one.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>

namespace bath::cli {
namespace {

constexpr const char* kUsage =
    "usage: bathassist-cli report --session ID [--db FILE] [--csv FILE]\n"
    "  --session ID  the session (see `bathassist-cli sessions`)\n"
    "  --db FILE     sessions database (default $BATH_SESSIONS_DB, else ~/.local/share/bathassist/sessions.db)\n"
    "  --csv FILE    write every sample with its Euler angles and errors as CSV\n"
    "CSV columns: seq,t_s,frame,path_fraction,state, ref_{x,y,z,qx,qy,qz,qw}, exe_{...}, truth_{nx,ny,nz,px,py,pz},\n"
    "distance_m, {roll,pitch,yaw}_ref_deg, {roll,pitch,yaw}_truth_deg, {roll,pitch,yaw}_err_deg (empty = unknown).\n";

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void writeValue(std::ostream& out, double v) {
  out << ',';
  if (std::isfinite(v)) out << v;
}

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

  std::ofstream csv;
  if (want_csv) {
    csv.open(csv_path);
    if (!csv) return fail("report", "--csv " + csv_path + ": cannot open for writing");
    csv.precision(10);
    csv << "seq,t_s,frame,path_fraction,state,ref_x,ref_y,ref_z,ref_qx,ref_qy,ref_qz,ref_qw,"
           "exe_x,exe_y,exe_z,exe_qx,exe_qy,exe_qz,exe_qw,truth_nx,truth_ny,truth_nz,truth_px,truth_py,truth_pz,"
           "distance_m,roll_ref_deg,pitch_ref_deg,yaw_ref_deg,roll_truth_deg,pitch_truth_deg,yaw_truth_deg,"
           "roll_err_deg,pitch_err_deg,yaw_err_deg\n";
  }
  TableOne table;
  long without_reference = 0, without_truth = 0;
  const double nan = std::nan("");
  for (const SessionSample& s : samples) {
    Eigen::Matrix3d ref = Eigen::Matrix3d::Identity(), truth = ref;
    const bool compare = s.reference && s.truth_normal;
    double distance_m = s.distance_m;
    if (!s.reference) ++without_reference;
    else if (!s.truth_normal) ++without_truth;
    if (compare) {
      ref = s.reference->orientation.normalized().toRotationMatrix();
      truth = TableOne::truthFrame(*s.truth_normal, ref);
      if (!std::isfinite(distance_m) && s.truth_point)
        distance_m = TableOne::surfaceDistance_m(s.reference->position, *s.truth_point, *s.truth_normal);
      table.add(ref, truth, distance_m);
    }
    if (!want_csv) continue;
    csv << s.seq;
    writeValue(csv, s.t_s);
    csv << ',';
    if (s.frame >= 0) csv << s.frame;
    writeValue(csv, s.path_fraction);
    csv << ',' << s.state;
    for (const auto* pose : {&s.reference, &s.executed})
      for (int k = 0; k < 7; ++k)
        writeValue(csv, !*pose ? nan : k < 3 ? (*pose)->position[k] : (*pose)->orientation.coeffs()[k - 3]);
    for (const auto* v : {&s.truth_normal, &s.truth_point})
      for (int k = 0; k < 3; ++k) writeValue(csv, *v ? (**v)[k] : nan);
    writeValue(csv, distance_m);
    const RollPitchYaw a = rollPitchYaw(ref), b = rollPitchYaw(truth);
    const double angles[] = {a.roll_rad, a.pitch_rad, a.yaw_rad, b.roll_rad, b.pitch_rad, b.yaw_rad};
    for (int k = 0; k < 3; ++k) writeValue(csv, s.reference ? angles[k] * kDegPerRad : nan);
    for (int k = 3; k < 6; ++k) writeValue(csv, compare ? angles[k] * kDegPerRad : nan);
    for (int k = 0; k < 3; ++k)
      writeValue(csv, compare ? angleDifference_rad(angles[k], angles[k + 3]) * kDegPerRad : nan);
    csv << '\n';
  }
  if (want_csv) {
    csv.close();
    if (!csv) return fail("report", "--csv " + csv_path + ": write failed");
  }

  std::printf("session %ld: %s, camera %s, arm %s\n", id, info->experiment.empty() ? "-" : info->experiment.c_str(),
              info->camera_spec.c_str(), info->arm_spec.c_str());
  std::printf("started %s, ended %s (%s)\n", info->started_utc.c_str(),
              info->ended_utc.empty() ? "never: still recording, or the process died" : info->ended_utc.c_str(),
              info->end_reason.empty() ? "-" : info->end_reason.c_str());
  std::printf("settings %s\n", info->settings_json.c_str());
  std::map<std::string, int> kinds;
  for (const SessionEvent& e : events) ++kinds[sessionEventKindName(e.kind)];
  std::printf("%zu samples (%ld without a reference pose, %ld without ground truth), %zu events:", samples.size(),
              without_reference, without_truth, events.size());
  for (const auto& [kind, count] : kinds) std::printf(" %s %d", kind.c_str(), count);
  std::printf("\n");
  int listed = 0;
  for (const SessionEvent& e : events) {
    if (e.kind != SessionEventKind::Halt && e.kind != SessionEventKind::Fault) continue;
    if (++listed > 20) break;
    std::printf("  %8.3f s  %-5s %s\n", e.t_s, sessionEventKindName(e.kind), e.reason.c_str());
  }
  if (want_csv) std::printf("wrote %zu samples to %s\n", samples.size(), csv_path.c_str());
  const TableOneRow& row = table.row();
  if (row.samples() == 0) {
    std::printf("no Table I: no sample of this session has both a reference pose and ground truth\n");
    return 0;
  }
  std::cout << TableOne::format("session " + std::to_string(id), row, paperTableOne(info->experiment));
  std::printf(
      "{\"session\":%ld,\"experiment\":\"%s\",\"roll_mae_deg\":%.4f,\"pitch_mae_deg\":%.4f,\"yaw_mae_deg\":%.4f,"
      "\"distance_mean_cm\":%.4f,\"distance_std_cm\":%.4f,\"samples\":%ld}\n",
      id, info->experiment.c_str(), row.roll_abs_deg.mean, row.pitch_abs_deg.mean, row.yaw_abs_deg.mean,
      row.distance_cm.mean, row.distance_cm.stddev(), row.samples());
  return 0;
}

const Registrar kReg{"report", "Table I report and CSV export of a recorded session", &runReport};

}  // namespace
}  // namespace bath::cli
