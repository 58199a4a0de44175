#include "devices/session_export.h"

#include "engine/wash_tally.h"

#include "engine/engine_state.h"
#include "engine/latency_histogram.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

namespace bath {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void writeValue(std::ostream& out, double v) {
  out << ',';
  if (std::isfinite(v)) out << v;
}

// The truth frame a pose of the sample is judged against: the object's own frame when the sample
// has it (yaw judged), else the true normal with the pose's own tangent (yaw not judged).
struct Judged {
  Eigen::Matrix3d pose;
  Eigen::Matrix3d truth;
  bool yaw = false;
};
std::optional<Judged> judged(const SessionSample& s, const std::optional<Pose>& pose) {
  if (!pose || !s.truth_normal) return std::nullopt;
  Judged out;
  out.pose = pose->orientation.normalized().toRotationMatrix();
  out.yaw = s.truth_tangent.has_value();
  out.truth = out.yaw ? toolFrame(*s.truth_normal, *s.truth_tangent)
                      : TableOne::normalOnlyTruthFrame(*s.truth_normal, out.pose);
  return out;
}

// The reference's distance from the true surface plane.
double referenceDistance_m(const SessionSample& s) {
  if (s.reference && s.truth_normal && s.truth_point)
    return TableOne::surfaceDistance_m(s.reference->position, *s.truth_point, *s.truth_normal);
  return std::nan("");
}

// The executed pose counts while the plan runs (not on the approach to its start, nor held).
bool executedJudged(const SessionSample& s) {
  return s.executed && std::string_view(s.state) == engineStateName(EngineState::Running) && s.path_fraction > 0.0;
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
    "truth_tx,truth_ty,truth_tz,"
    "distance_m,roll_ref_deg,pitch_ref_deg,yaw_ref_deg,roll_truth_deg,pitch_truth_deg,yaw_truth_deg,"
    "roll_err_deg,pitch_err_deg,yaw_err_deg,exe_roll_err_deg,exe_pitch_err_deg,exe_yaw_err_deg,cycle_ms,latency_ms";

SampleAngles sampleAngles(const SessionSample& s) {
  SampleAngles out;
  if (s.reference) out.reference = rollPitchYaw(s.reference->orientation.normalized().toRotationMatrix());
  // The truth of the plots: the object's own frame, or (without one) the normal with the reference's tangent.
  if (const auto j = judged(s, s.reference ? s.reference : s.executed)) out.truth = rollPitchYaw(j->truth);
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
    for (const auto* v : {&s.truth_normal, &s.truth_point, &s.truth_tangent})
      for (int k = 0; k < 3; ++k) writeValue(csv, *v ? (**v)[k] : nan);
    writeValue(csv, std::isfinite(s.distance_m) ? s.distance_m : referenceDistance_m(s));
    const SampleAngles a = sampleAngles(s);
    const double ref[] = {a.reference ? a.reference->roll_rad : nan, a.reference ? a.reference->pitch_rad : nan,
                          a.reference ? a.reference->yaw_rad : nan};
    const double tru[] = {a.truth ? a.truth->roll_rad : nan, a.truth ? a.truth->pitch_rad : nan,
                          a.truth ? a.truth->yaw_rad : nan};
    for (double v : ref) writeValue(csv, v * kDegPerRad);
    for (double v : tru) writeValue(csv, v * kDegPerRad);
    // Errors as Table I counts them (errorAngles, about the truth's own axes); yaw only where the
    // truth is the object's frame. Then the executed pose against the same truth.
    for (const auto& j : {judged(s, s.reference), judged(s, s.executed)}) {
      const RollPitchYaw e = j ? errorAngles(j->pose, j->truth) : RollPitchYaw{};
      writeValue(csv, j ? e.roll_rad * kDegPerRad : nan);
      writeValue(csv, j ? e.pitch_rad * kDegPerRad : nan);
      writeValue(csv, j && j->yaw ? e.yaw_rad * kDegPerRad : nan);
    }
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
  TableOne reference, executed;
  long without_reference = 0, without_truth = 0;
  for (const SessionSample& s : samples) {
    if (!s.reference && !s.executed) ++without_reference;
    else if (!s.truth_normal) ++without_truth;
    if (const auto j = judged(s, s.reference)) reference.add(j->pose, j->truth, referenceDistance_m(s), j->yaw);
    if (executedJudged(s))
      if (const auto j = judged(s, s.executed)) executed.add(j->pose, j->truth, s.distance_m, j->yaw);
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
  const TableOneRow& ref_row = reference.row();
  const TableOneRow& exe_row = executed.row();
  if (has_table) *has_table = ref_row.samples() > 0 || exe_row.samples() > 0;
  if (ref_row.samples() == 0 && exe_row.samples() == 0) {
    out += "no Table I: no sample of this session has both a pose and ground truth\n";
    return out;
  }
  // Reference: the fitted pose against the truth, its distance from the true plane. Executed: the
  // arm's pose while the plan ran against the same truth, its distance the range finder's reading.
  out += TableOne::formatHeader();
  if (ref_row.samples() > 0) out += TableOne::formatRow("reference", ref_row);
  if (exe_row.samples() > 0) out += TableOne::formatRow("executed", exe_row);
  if (const PaperTableOneRow* paper = paperTableOne(info.experiment)) out += TableOne::formatPaperRow(*paper);
  if (!ref_row.yawJudged() && !exe_row.yawJudged())
    out += "yaw n/a: the truth knows no object frame here (normals only), so only roll and pitch are judged\n";
  for (const auto& [name, row] : {std::pair<const char*, const TableOneRow*>{"reference", &ref_row}, {"executed", &exe_row}}) {
    if (row->samples() == 0) continue;
    out += printf1("{\"session\":%lld,\"experiment\":\"%s\",\"row\":\"%s\",", id, info.experiment.c_str(), name) +
           TableOne::jsonFields(*row) + printf1(",\"samples\":%ld}\n", row->samples());
  }
  return out;
}

}  // namespace bath
