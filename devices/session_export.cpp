#include "devices/session_export.h"

#include "engine/wash_tally.h"

#include "engine/latency_histogram.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>

namespace bath {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void writeValue(std::ostream& out, double v) {
  out << ',';
  if (std::isfinite(v)) out << v;
}

// The reference and truth rotation matrices of a sample, when both exist.
bool comparison(const SessionSample& s, Eigen::Matrix3d* ref, Eigen::Matrix3d* truth) {
  if (!s.reference || !s.truth_normal) return false;
  *ref = s.reference->orientation.normalized().toRotationMatrix();
  *truth = TableOne::truthFrame(*s.truth_normal, *ref);
  return true;
}

// The sample's distance, or the reference's distance from the true plane when none was measured.
double sampleDistance_m(const SessionSample& s) {
  if (std::isfinite(s.distance_m)) return s.distance_m;
  if (s.reference && s.truth_normal && s.truth_point)
    return TableOne::surfaceDistance_m(s.reference->position, *s.truth_point, *s.truth_normal);
  return std::nan("");
}

std::string printf1(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string printf1(const char* format, ...) {
  char buf[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

// "p50 a, p99 b, max c ms over N <what>", from the histogram the run's own summary uses.
std::string percentiles(const LatencyHistogram& h, const char* what) {
  return printf1("p50 %.3f, p99 %.3f, max %.3f ms over %llu %s", h.quantileMicros(0.50) / 1000.0,
                 h.quantileMicros(0.99) / 1000.0, h.maxMicros() / 1000.0, static_cast<unsigned long long>(h.count()),
                 what);
}

}  // namespace

const char* const kSessionCsvHeader =
    "seq,t_s,frame,path_fraction,state,ref_x,ref_y,ref_z,ref_qx,ref_qy,ref_qz,ref_qw,"
    "exe_x,exe_y,exe_z,exe_qx,exe_qy,exe_qz,exe_qw,truth_nx,truth_ny,truth_nz,truth_px,truth_py,truth_pz,"
    "distance_m,roll_ref_deg,pitch_ref_deg,yaw_ref_deg,roll_truth_deg,pitch_truth_deg,yaw_truth_deg,"
    "roll_err_deg,pitch_err_deg,yaw_err_deg,cycle_ms,latency_ms";

SampleAngles sampleAngles(const SessionSample& s) {
  SampleAngles out;
  Eigen::Matrix3d ref, truth;
  if (s.reference) out.reference = rollPitchYaw(s.reference->orientation.normalized().toRotationMatrix());
  if (comparison(s, &ref, &truth)) out.truth = rollPitchYaw(truth);
  if (s.executed) out.executed = rollPitchYaw(s.executed->orientation.normalized().toRotationMatrix());
  return out;
}

bool writeSessionCsv(const std::string& path, const std::vector<SessionSample>& samples, std::string* error) {
  std::ofstream csv(path);
  if (!csv) {
    if (error) *error = path + ": cannot open for writing";
    return false;
  }
  csv.precision(10);
  csv << kSessionCsvHeader << '\n';
  const double nan = std::nan("");
  for (const SessionSample& s : samples) {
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
    writeValue(csv, sampleDistance_m(s));
    const SampleAngles a = sampleAngles(s);
    const double ref[] = {a.reference ? a.reference->roll_rad : nan, a.reference ? a.reference->pitch_rad : nan,
                          a.reference ? a.reference->yaw_rad : nan};
    const double tru[] = {a.truth ? a.truth->roll_rad : nan, a.truth ? a.truth->pitch_rad : nan,
                          a.truth ? a.truth->yaw_rad : nan};
    for (double v : ref) writeValue(csv, v * kDegPerRad);
    for (double v : tru) writeValue(csv, v * kDegPerRad);
    for (int k = 0; k < 3; ++k) writeValue(csv, a.truth ? angleDifference_rad(ref[k], tru[k]) * kDegPerRad : nan);
    writeValue(csv, s.cycle_ms);
    writeValue(csv, s.latency_ms);
    csv << '\n';
  }
  csv.close();
  if (!csv) {
    if (error) *error = path + ": write failed";
    return false;
  }
  return true;
}

std::string sessionReportText(const SessionInfo& info, const std::vector<SessionSample>& samples,
                              const std::vector<SessionEvent>& events, const std::string& csv_line,
                              bool* has_table) {
  TableOne table;
  long without_reference = 0, without_truth = 0;
  for (const SessionSample& s : samples) {
    Eigen::Matrix3d ref, truth;
    if (!s.reference) ++without_reference;
    else if (!s.truth_normal) ++without_truth;
    if (comparison(s, &ref, &truth)) table.add(ref, truth, sampleDistance_m(s));
  }
  const long long id = static_cast<long long>(info.id);
  std::string out;
  out += printf1("session %lld: %s, camera %s, arm %s\n", id, info.experiment.empty() ? "-" : info.experiment.c_str(),
                 info.camera_spec.c_str(), info.arm_spec.c_str());
  out += printf1("started %s, ended %s (%s)\n", info.started_utc.c_str(),
                 info.ended_utc.empty() ? "never: still recording, or the process died" : info.ended_utc.c_str(),
                 info.end_reason.empty() ? "-" : info.end_reason.c_str());
  out += "settings " + info.settings_json + "\n";
  if (WashTally tally; parseTallyFields(info.end_reason, &tally)) out += "path   " + describeTally(tally) + "\n";
  std::map<std::string, int> kinds;
  for (const SessionEvent& e : events) ++kinds[sessionEventKindName(e.kind)];
  out += printf1("%zu samples (%ld without a reference pose, %ld without ground truth), %zu events:", samples.size(),
                 without_reference, without_truth, events.size());
  for (const auto& [kind, count] : kinds) out += printf1(" %s %d", kind.c_str(), count);
  out += "\n";
  int listed = 0;
  for (const SessionEvent& e : events) {
    if (e.kind != SessionEventKind::Halt && e.kind != SessionEventKind::Fault) continue;
    if (++listed > 20) break;
    out += printf1("  %8.3f s  %-5s %s\n", e.t_s, sessionEventKindName(e.kind), e.reason.c_str());
  }
  auto cycle = std::make_unique<LatencyHistogram>(), latency = std::make_unique<LatencyHistogram>();
  for (const SessionSample& s : samples) {
    if (std::isfinite(s.cycle_ms)) cycle->record(s.cycle_ms * 1000.0);
    if (std::isfinite(s.latency_ms)) latency->record(s.latency_ms * 1000.0);
  }
  if (cycle->count() == 0) {
    out += "engine timing: not recorded (evaluation, or a session of schema 1)\n";
  } else {
    out += "engine cycle " + percentiles(*cycle, "cycles") + "\n";
    if (latency->count() > 0) out += "frame-to-pose " + percentiles(*latency, "frames") + "\n";
  }
  if (!csv_line.empty()) out += csv_line + "\n";
  const TableOneRow& row = table.row();
  if (has_table) *has_table = row.samples() > 0;
  if (row.samples() == 0) {
    out += "no Table I: no sample of this session has both a reference pose and ground truth\n";
    return out;
  }
  out += TableOne::format("session " + std::to_string(id), row, paperTableOne(info.experiment));
  out += printf1(
      "{\"session\":%lld,\"experiment\":\"%s\",\"roll_mae_deg\":%.4f,\"pitch_mae_deg\":%.4f,\"yaw_mae_deg\":%.4f,"
      "\"distance_mean_cm\":%.4f,\"distance_std_cm\":%.4f,\"samples\":%ld}\n",
      id, info.experiment.c_str(), row.roll_abs_deg.mean, row.pitch_abs_deg.mean, row.yaw_abs_deg.mean,
      row.distance_cm.mean, row.distance_cm.stddev(), row.samples());
  return out;
}

}  // namespace bath
