// bathassist-cli run: streams a routine headless (camera -> engine -> arm) and prints a summary.
#include "cli/command.h"
#include "cli/step_coverage.h"

#include "devices/arm.h"
#include "devices/camera.h"
#include "devices/robot_model.h"
#include "devices/robot_self_filter.h"
#include "devices/simulated_arm.h"
#include "devices/simulated_camera.h"
#include "devices/session_recorder.h"
#include "engine/engine.h"
#include "engine/engine_factory.h"
#include "engine/navigation_controller.h"
#include "engine/routine.h"
#include "engine/segmentation.h"
#if BATH_HAVE_DDS
#include "devices/dds/dds_domain.h"
#include "devices/dds/ros2_plan_publisher.h"
#endif

#include <malloc.h>
#include <unistd.h>

#include <csignal>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>
#include <thread>

namespace {

constexpr const char* kName = "run";

// Ctrl+C (or a kill) ends the run like --duration: a controlled halt and the summary, never an
// arm left with its last command.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

bath::cli::CommandSpec runSpec() {
  using bath::cli::Range;
  return bath::cli::CommandSpec(kName, "stream a routine headless (camera -> engine -> arm) and summarise")
      .describe(
          "Streams a washing routine headless at the engine rate and prints a summary: poses sent,\n"
          "what of the path was washed and what was skipped or gone round and why, halts and why,\n"
          "timing (cycle p50/p99, frame-to-pose latency, deadline misses), memory; then one JSON line\n"
          "(washed_fraction, skipped_fraction, halts, state, frame_to_pose_p99_ms, deadline_miss_fraction,\n"
          "step_coverage, min_transfer_clearance_m, ...). A routine file of several steps (schema version 3,\n"
          "docs/routine-file.md) runs them in order with a safe transfer between them.\n"
          "It streams until the routine ends, --duration passes, a recording ends, or Ctrl+C.")
      .text("routine", "FILE",
            "routine JSON: {\"path\": \"sinusoid\", \"speed_m_s\": 0.05 | \"duration_s\": 20,\n"
            "\"repetitions\": 1, \"standoff_m\": 0.20, \"region\": \"back\"} (all but path optional),\n"
            "or a GUI routine file, or a wash of several steps (docs/routine-file.md)")
      .files()
      .text("path", "NAME", "a library path with default settings (default sinusoid) instead of --routine")
      .words(bath::cli::pathWords())
      .notTogether("routine", "path")
      .text("camera", "SPEC", "depth source (default sim:box-static)")
      .words(bath::cli::cameraWords())
      .text("arm", "sim|dds", "simulated arm (default) or ROS 2 over DDS (rt/bathassist/target_pose)")
      .words({"sim", "dds"})
      .real("duration", "S", Range::openClosed(0.0, 86400.0),
            "stream at most S seconds (default: until the routine ends, at most 24 h); a routine\n"
            "still running then is stopped with a controlled halt")
      .unit("s")
      .real("rate", "HZ", Range::closed(10.0, 1000.0), "engine rate (default 100)")
      .unit("Hz")
      .text("log", "FILE", "one line per second (state, poses, timing, memory) plus every engine event")
      .files()
      .integer("domain", "N", Range::closed(0, 232), "DDS domain id (default $ROS_DOMAIN_ID, else 0), for the arm and the plan")
      .text("frame-id", "ID", "DDS header frame (default base_link)")
      .text("region", "SPEC",
            "segmentation (overrides the routine's region_spec, default preset:back):\n"
            "preset:back | preset:LIMB[@U0,V0,U1,V1] (left-upper-arm, right-forearm, left-lower-leg, ...) |\n"
            "rect:U0,V0,U1,V1 | box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX")
      .words({"preset:back", "preset:left-upper-arm", "preset:right-upper-arm", "preset:left-forearm",
              "preset:right-forearm", "preset:left-lower-leg", "preset:right-lower-leg", "rect:", "box:"})
      .text("obstacle", "CX,CY,R[,MARGIN]",
            "a disk the motion goes around, canonical units (added to the routine's obstacles)")
      .repeatable()
      .choice("mapper", "M", {"fitter", "window-pca"}, "fitter (the method, default) or window-pca (the simple baseline)")
      .choice("motion", "M", {"planner", "constant"},
              "planner (navigation-function controller, default) or constant (constant speed,\nignores obstacles)")
      .choice("arm-visible", "on|off", {"on", "off"},
              "simulated cameras draw the simulated arm (its URDF links) into their frames (default off\n"
              "for now: the back's segmentation does not yet survive the arm's band; docs/self-filter.md)")
      .choice("self-filter", "on|off", {"on", "off"},
              "mask the pixels the arm's model explains before segmentation, with a surface memory\n"
              "under the tool (default off for now, as --arm-visible; docs/self-filter.md)")
      .text("robot-urdf", "FILE", "the arm's links as URDF collision shapes (default: the one shipped, robot/bathassist_arm.urdf)")
      .files()
      .text("session-db", "FILE",
            "record the run as a session into FILE (default $BATH_SESSIONS_DB, else\n"
            "~/.local/share/bathassist/sessions.db)")
      .files()
      .flag("no-session", "record nothing")
      .flag("rviz", "publish the plan for RViz2 (rt/bathassist/preview_path, preview_poses, target,\n"
                    "region, rt/tf_static); on by itself with --arm dds or a ros2: camera")
      .notTogether("session-db", "no-session")
      .footnote("DDS runs loopback-only with multicast off unless CYCLONEDDS_URI is set.");
}

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

std::string poseText(const bath::Pose& p) {
  return fmt("(%.3f, %.3f, %.3f)", p.position.x(), p.position.y(), p.position.z());
}

int runCommand(const bath::cli::ParsedArgs& args) {
  using namespace bath;
  const bool have_routine = args.has("routine");
  const std::string routine_file = args.text("routine");
  const std::string path_name = args.text("path", "sinusoid");
  const std::string camera_spec = args.text("camera", "sim:box-static");
  const std::string arm_spec = args.text("arm", "sim");
  const std::string log_file = args.text("log");
  const double duration_s = args.real("duration", 86400.0);
  const double rate_hz = args.real("rate", 100.0);
  // ROS 2's convention: the domain is ROS_DOMAIN_ID unless given (a ros2: camera always reads it).
  long long domain = args.integer("domain", 0);
#if BATH_HAVE_DDS
  if (!args.has("domain")) {
    int env_domain = 0;
    std::string why;
    if (!DdsDomain::rosDomainFromEnvironment(&env_domain, &why)) return cli::fail(kName, why);
    domain = env_domain;
  }
#endif

  // Depth frames (~0.9 MB each, 30 a second) are recycled from the heap and the heap is never
  // trimmed: no mmap/munmap (and no page faults) on the engine thread when it drops the last
  // reference to a frame, and resident memory settles after warm-up instead of stepping when
  // glibc's dynamic mmap threshold moves.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
  std::string error;
  std::optional<WashPlan> wash;  // its steps in order
  if (have_routine) {
    wash = loadWashPlanFile(routine_file, &error);
  } else if (auto one = routineForPath(path_name, &error)) {
    wash = WashPlan::single(std::move(*one));
  }
  if (!wash) return cli::fail(kName, (have_routine ? "--routine " : "--path ") + error);
  const bool multi_step = wash->steps.size() > 1;
  if (multi_step && (args.has("region") || args.has("obstacle")))
    return cli::fail(kName, std::string(args.has("region") ? "--region" : "--obstacle") + ": the routine has " +
                                std::to_string(wash->steps.size()) +
                                " steps, each with its own region and sensitive areas; give them in the file");
  Routine* routine = &wash->steps.front();
  if (args.has("region")) {
    const std::string text = args.text("region");
    if (!parseRegionSpec(text, &error)) return cli::fail(kName, "--region " + text + ": " + error);
    routine->region_spec = text;
  }
  for (const auto& o : args.all("obstacle")) {
    Obstacle obstacle;
    if (!cli::parseDiskOption("--obstacle", o, &obstacle, &error)) return cli::fail(kName, error);
    routine->obstacles.push_back(obstacle);
  }
  if (!NavigationController().setObstacles(routine->obstacles, &error)) return cli::fail(kName, "--obstacle: " + error);
  MethodEngineOptions method;
  if (args.text("mapper", "fitter") == "window-pca") method.mapper = MapperKind::WindowPca;
  if (args.text("motion", "planner") == "constant") method.motion = MotionKind::ConstantSpeed;

  std::ofstream log;
  if (!log_file.empty()) {
    log.open(log_file);
    if (!log) return cli::fail(kName, "--log " + log_file + ": cannot be written");
  }
  CameraOptions camera_options;
  camera_options.arm_visible = args.text("arm-visible", "off") == "on";
  const bool self_filter_on = args.text("self-filter", "off") == "on";
  auto camera = makeCamera(camera_spec, camera_options, &error);
  if (!camera) return cli::fail(kName, "--camera " + error);
  auto* sim_camera = dynamic_cast<SimulatedCamera*>(camera.get());
  // The arm's model: for the self-filter and for drawing the arm into simulated frames. A file that
  // cannot be read is a one-line error before anything moves.
  std::shared_ptr<const RobotModel> robot;
  if (self_filter_on || (sim_camera && camera_options.arm_visible)) {
    const std::string urdf = args.text("robot-urdf", RobotModel::defaultPath());
    robot = RobotModel::load(urdf, &error);
    if (!robot) return cli::fail(kName, (args.has("robot-urdf") ? "--robot-urdf " : "") + error);
  }

  // Every run is a session unless --no-session; a database that cannot be opened is reported and
  // the run goes on unrecorded.
  const std::string session_db = args.text("session-db", defaultSessionDbPath());
  const bool record = !args.flag("no-session");
  SessionRecorder recorder;
  if (record && !recorder.openStore(session_db, &error))
    std::cerr << "bathassist-cli run: not recording the session: " << error << "\n";

  ArmOptions arm_options;
  Camera* cam = camera.get();
  arm_options.surface = [cam] { return cam->latest(); };
  // A simulated arm before a simulated camera starts parked (RobotMount::parked_tool), out of
  // the camera's view of the back, whether it is drawn or not (so runs with and without it compare).
  arm_options.initial_pose.position =
      sim_camera && arm_spec == "sim" ? method.camera_to_base * RobotMount{}.parked_tool : Eigen::Vector3d(0.0, 0.0, 0.5);
  arm_options.dds_domain_id = static_cast<int>(domain);
  if (args.has("frame-id")) arm_options.dds_frame_id = args.text("frame-id");
  auto arm = makeArm(arm_spec, arm_options, &error);
  if (!arm) return cli::fail(kName, "--arm " + error);
  if (!arm->start(&error)) return cli::fail(kName, "--arm " + arm_spec + ": " + error);
  if (auto* sim_arm = dynamic_cast<SimulatedArm*>(arm.get()); sim_arm && sim_camera && robot) {
    const Eigen::Isometry3d base_to_camera = method.camera_to_base.inverse();
    sim_camera->setRobot(robot, RobotMount{}, [sim_arm, base_to_camera](Clock::time_point t, Pose* tool) {
      Pose in_base;
      if (!sim_arm->executedAt(t, &in_base)) return false;
      tool->position = base_to_camera * in_base.position;
      tool->orientation = Eigen::Quaterniond(base_to_camera.linear() * in_base.rotation());
      return true;
    });
  }

  EngineConfig config;
  config.rate_hz = rate_hz;
  config.camera_rate_hz = camera->nominalRateHz();
  const auto engine_owner = makeMethodEngine(config, [cam] { return cam->latest(); }, arm.get(), method);
  Engine& engine = *engine_owner;
  engine.setRecordSink(recorder.sink());
  if (self_filter_on) {
    RobotSelfFilterConfig filter_config;
    filter_config.camera_to_base = method.camera_to_base;
    engine.setSelfFilter(std::make_unique<RobotSelfFilter>(robot, filter_config));
  }
  camera->start();
  // Start once the camera delivers, so a slow first frame is not reported as a stale camera.
  for (int i = 0; i < 300 && !camera->latest(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (!camera->latest()) {
    const std::string why = camera->status().message;
    return cli::fail(kName, "--camera " + camera_spec + ": no frame within 3 s" + (why.empty() ? "" : " (" + why + ")"));
  }
  // Likewise wait for the arm (a DDS peer must be discovered and report its pose first).
  ArmFeedback arm_state = arm->feedback(Clock::now());
  for (int i = 0; i < 1000 && arm_state.connection != ArmConnection::Connected; ++i) {
    if (i == 50) std::cerr << "bathassist-cli run: waiting for the arm: " << arm_state.message << "\n";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    arm_state = arm->feedback(Clock::now());
  }
  if (arm_state.connection != ArmConnection::Connected)
    return cli::fail(kName, "--arm " + arm_spec + ": not connected within 10 s: " + arm_state.message);
  std::int64_t session_id = 0;
  if (recorder.recording()) {
    SessionInfo info;
    info.experiment = "run";
    info.camera_spec = camera_spec;
    info.arm_spec = arm_spec;
    info.settings_json = fmt("{\"duration_s\":%.3f,\"rate_hz\":%.1f", duration_s, rate_hz) + ",\"mapper\":\"" +
                         (method.mapper == MapperKind::Fitter ? "fitter" : "window-pca") + "\",\"motion\":\"" +
                         (method.motion == MotionKind::Planner ? "planner" : "constant") + "\",\"region\":\"" +
                         routine->region_spec + "\"}";
    info.routine_json = "{\"path\":\"" + routine->path_name + "\"}";
    if (multi_step) {
      info.routine_json = "{\"steps\":[";
      for (std::size_t i = 0; i < wash->steps.size(); ++i)
        info.routine_json += std::string(i ? "," : "") + "{\"path\":\"" + wash->steps[i].path_name + "\"}";
      info.routine_json += "]}";
    }
    if (have_routine) {
      std::ifstream in(routine_file);
      std::stringstream text_in;
      text_in << in.rdbuf();
      info.routine_json = text_in.str();
    }
    session_id = recorder.begin(info, &error);
    if (session_id == 0) std::cerr << "bathassist-cli run: not recording the session: " << error << "\n";
  }
  engine.loadPlan(*wash);
  engine.start();
  engine.startThread();
  g_interrupted = 0;
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);

  // The plan for RViz2: published from its own thread out of the snapshot this loop reads (the
  // engine's snapshot has one reader), never from the engine cycle.
  std::mutex plan_mutex;
  EngineSnapshot plan_snapshot;
  bool plan_ready = false;
#if BATH_HAVE_DDS
  std::unique_ptr<Ros2PlanPublisher> plan;
  if (args.flag("rviz") || arm_spec == "dds" || camera_spec.rfind("ros2:", 0) == 0) {
    Ros2PlanOptions plan_options;
    plan_options.domain_id = static_cast<int>(domain);
    plan_options.base_frame = arm_options.dds_frame_id;
    const DepthFramePtr first = camera->latest();
    plan_options.camera_frame = first && !first->frame_id.empty() ? first->frame_id : "bathassist_camera";
    plan_options.camera_to_base = method.camera_to_base;
    plan = Ros2PlanPublisher::open(
        plan_options,
        [&](EngineSnapshot* out) {
          std::lock_guard lock(plan_mutex);
          if (plan_ready) *out = plan_snapshot;
          return plan_ready;
        },
        &error, [cam] { return cam->latest(); });
    if (plan) {
      plan->setRegionSpec(routine->region_spec);
      plan->start();
    }
    else std::cerr << "bathassist-cli run: not publishing the plan for RViz2: " << error << "\n";
  }
#else
  if (args.flag("rviz")) return cli::fail(kName, "--rviz: this build has no ROS 2 / DDS support");
#endif

  auto say = [&](const std::string& line) {
    if (log.is_open()) log << line << "\n";
  };
  for (std::size_t i = 0; multi_step && i < wash->steps.size(); ++i)
    say("run: " + describeStep(*wash, i) + ": " + wash->steps[i].path_name + ", region " + wash->steps[i].region_spec +
        fmt(", stand-off %.2f m", wash->steps[i].standoff_m));
  say("run: routine " + routine->path_name + ", region " + routine->region_spec + ", camera " + camera_spec + " (" + camera->description() + "), arm " +
      arm->description() + fmt(", rate %.0f Hz, duration %.1f s", rate_hz, duration_s));
  std::map<std::string, int> halts;
  auto drain = [&] {
    while (auto ev = engine.popEvent()) {
      const double t = std::chrono::duration<double>(ev->time.time_since_epoch()).count();
      say(fmt("event t=%.3f ", t) + ev->message);
      if (ev->kind == EngineEventKind::Halt || ev->kind == EngineEventKind::Rejected) {
        ++halts[haltReasonName(ev->reason)];
        std::cerr << "bathassist-cli run: halt: " << ev->message << "\n";
      } else if (ev->kind == EngineEventKind::CommandRefused) {
        std::cerr << "bathassist-cli run: " << ev->message << "\n";
      }
    }
  };

  const auto t0 = std::chrono::steady_clock::now();
  // Resident memory: at 1 s, at 2 s (after warm-up: glibc raises its mmap threshold once the first
  // frames are freed, which moves frame buffers onto the heap), at the end of streaming, and the max.
  double rss_1s_mib = 0.0, rss_start_mib = 0.0, rss_last_mib = 0.0, rss_max_mib = 0.0;
  double range_sum_m = 0.0, track_err_sum_m = 0.0;
  long range_n = 0, track_n = 0;
  double obstacle_clearance = 1e9;
  bool obstacle_entered = false;
  int second = 0;
  std::string end_state = "running";
  // Each step's coverage and the transfers' clearance, from the snapshots this loop samples.
  cli::StepCoverage coverage(wash->steps.size(), method.camera_to_base);
  bool transferred = false;
  while (true) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    drain();
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EngineSnapshot snapshot;
    const EngineSnapshot* snap = engine.snapshot(&snapshot) ? &snapshot : nullptr;
    if (snap) {
      std::lock_guard lock(plan_mutex);
      plan_snapshot = *snap;
      plan_ready = true;
    }
    if (snap && snap->approached) {
      // Distance of the canonical target outside the nearest inflated obstacle (negative = inside).
      for (const Obstacle& o : routine->obstacles) {
        const Eigen::Vector2d local = snap->canonical_target - o.centre;
        const double outside = local.norm() - o.inflatedSemiAxes().maxCoeff();
        if (o.contains(snap->canonical_target)) obstacle_entered = true;
        obstacle_clearance = std::min(obstacle_clearance, outside);
      }
    }
    if (snap && snap->state == EngineState::Running && snap->transfer_phase == TransferPhase::Traverse &&
        snap->executed_valid) {
      transferred = true;
      coverage.addTransfer(snap->executed.position, camera->latest());
    }
    if (snap && snap->state == EngineState::Running && snap->approached && snap->transfer_phase == TransferPhase::None &&
        snap->step_index < wash->steps.size()) {
      const std::size_t k = snap->step_index;
      if (!coverage.hasRegion(k))
        if (const DepthFramePtr frame = camera->latest()) {
          std::string why;
          if (!coverage.setRegion(k, *frame, wash->steps[k].region_spec, &why))
            say("coverage: " + describeStep(*wash, k) + ": " + why + " (trying the next frame)");
        }
      if (snap->executed_valid) coverage.addTool(k, snap->executed, wash->steps[k].standoff_m);
    }
    if (snap && snap->state == EngineState::Running && snap->approached) {
      if (std::isfinite(snap->range_m)) {
        range_sum_m += snap->range_m;
        ++range_n;
      }
      if (snap->executed_valid && snap->target_valid) {
        track_err_sum_m += (snap->executed.position - snap->target.position).norm();
        ++track_n;
      }
    }
    if (elapsed_s >= second + 1.0 || elapsed_s >= duration_s) {
      ++second;
      const double rss = residentMiB();
      if (second == 1) rss_1s_mib = rss;
      if (second == 2 || rss_start_mib == 0.0) rss_start_mib = rss;
      rss_last_mib = rss;
      rss_max_mib = std::max(rss_max_mib, rss);
      if (snap) {
        say(fmt("t=%.1f s ", elapsed_s) + "state " + engineStateName(snap->state) + ", halt " +
            haltReasonName(snap->halt_reason) + fmt(", progress %.3f, washed %.3f, not washed %.3f", snap->progress, snap->tally.washed,
                                                      snap->tally.notWashed()) + ", target " +
            poseText(snap->target) + ", commanded " + poseText(snap->commanded) +
            fmt(" at %.3f m/s", snap->commanded_velocity_m_s.norm()) + ", executed " + poseText(snap->executed) +
            fmt(", range %.3f m, rss %.1f MiB", snap->range_m, rss) + ", " + snap->timing.describe());
      }
    }
    if (snap) end_state = engineStateName(snap->state);
    // The routine has ended: nothing more will move.
    if (snap && snap->state == EngineState::Finished) break;
    // A recording that has ended sends nothing more: the arm would hold for ever.
    if (camera->status().state == SourceState::Ended) {
      std::cerr << "bathassist-cli run: the recording has ended: stopping the arm\n";
      end_state = "recording ended";
      break;
    }
    if (elapsed_s >= duration_s) break;
    if (g_interrupted) {
      std::cerr << "bathassist-cli run: interrupted: stopping the arm\n";
      break;
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const double streamed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Halts while streaming: the stop that ends the run below is not one of them.
  int halts_while_streaming = 0;
  for (const auto& [why, n] : halts) halts_while_streaming += n;
  engine.stop();  // controlled halt, then hold
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  engine.stopThread();
  drain();
  EngineSnapshot end_snapshot;
  const WashTally tally = engine.snapshot(&end_snapshot) ? end_snapshot.tally : WashTally{};
  recorder.end((end_state == "finished" ? "completed; " : "stopped after --duration (" + end_state + "); ") +
               tallyFields(tally));
  std::string session_error;
  const bool session_ok = session_id == 0 || recorder.flush(&session_error);
  camera->stop();
  const double rss_end_mib = residentMiB();
  EngineSnapshot final_snapshot;
  const EngineSnapshot* final_snap = engine.snapshot(&final_snapshot) ? &final_snapshot : nullptr;
  arm->stop();

  const TimingSummary timing = engine.timingSummary();
  std::ostringstream out;
  out << "run summary\n";
  out << "  routine        " << routine->path_name << fmt(" (standoff %.2f m, region ", routine->standoff_m)
      << routine->region << fmt(", surface speed cap %.2f m/s)\n", engine.safety().speedCap_m_s());
  out << "  method         " << (method.mapper == MapperKind::Fitter ? "fitter" : "window-pca") << " mapper, "
      << (method.motion == MotionKind::Planner ? "planner" : "constant-speed") << " motion, region "
      << routine->region_spec << ", " << routine->obstacles.size() << " obstacle(s)\n";
  out << "  poses sent     " << engine.commandsSent() << fmt(" in %.1f s", streamed_s) << "\n";
  out << "  progress       " << fmt("%.3f", final_snap ? final_snap->progress : 0.0) << " of the routine, "
      << (end_state == "finished" ? "routine finished" : "state " + end_state + " when streaming ended") << "\n";
  out << "  washed         " << describeTally(tally) << "\n";
  std::string coverage_json = "[";
  for (std::size_t i = 0; i < wash->steps.size(); ++i) {
    const double c = coverage.coverage(i);
    coverage_json += std::string(i ? "," : "") + (std::isfinite(c) ? fmt("%.4f", c) : std::string("null"));
    const WashTally* step_tally = final_snap && final_snap->finished_step_tallies && i < final_snap->finished_step_tallies->size()
                                      ? &(*final_snap->finished_step_tallies)[i]
                                      : nullptr;
    out << "  " << (multi_step ? describeStep(*wash, i) : std::string("step 1")) << ": " << wash->steps[i].path_name
        << " on " << wash->steps[i].region_spec << ", "
        << (std::isfinite(c) ? fmt("%.1f %% of the region's visible surface within 3 cm of the tool", 100.0 * c) +
                                   (coverage.regionFromTruth(i) ? " (the scene's own part)" : " (as segmented)")
                             : std::string("never washed (no coverage)"))
        << (step_tally ? "; " + describeTally(*step_tally) : std::string("; not finished")) << "\n";
  }
  coverage_json += "]";
  const TransferFigures transfer = engine.transferFigures();
  const double truth_clearance = coverage.minTransferClearance_m();
  if (multi_step)
    out << "  transfers      " << transfer.transfers << fmt(" at %.2f m from the skin", wash->transfer_distance_m)
        << (transferred && std::isfinite(truth_clearance)
                ? fmt(", closest %.3f m to the body while moving across, against the ", truth_clearance) +
                      (coverage.transferAgainstTruth() ? "scene's truth" : "measured depth")
                : std::string(", none moved across"))
        << (std::isfinite(transfer.min_clearance_m)
                ? fmt("; engine's live check of the commanded tool: closest %.3f m across, %.3f m over the whole "
                      "transfer (retreat and approach end at the stand-off), ",
                      transfer.min_traverse_clearance_m, transfer.min_clearance_m) +
                      fmt("%.0f cycle(s) refused", static_cast<double>(transfer.halts))
                : std::string())
        << "\n";
  int halt_total = 0;
  std::string halt_text;
  for (const auto& [why, n] : halts) {
    halt_total += n;
    halt_text += (halt_text.empty() ? "" : ", ") + why + " x" + std::to_string(n);
  }
  out << "  halts          " << halt_total << (halt_text.empty() ? "" : " (" + halt_text + ")") << "\n";
  out << "  rejected poses " << engine.safety().rejectedTargets() << "\n";
  out << "  unseen path    " << engine.unmappableAvoided()
      << " stretch(es) the camera could not see, gone round or skipped before the tool got there\n";
  out << "  cycle time     " << fmt("p50 %.3f ms, p99 %.3f ms, max %.3f ms", timing.cycle_p50_us / 1e3,
                                    timing.cycle_p99_us / 1e3, timing.cycle_max_us / 1e3)
      << " over " << timing.cycles << " cycles (start to the command handed to the arm)\n";
  out << "  whole cycle    " << fmt("p50 %.3f ms, p99 %.3f ms, max %.3f ms", timing.work_p50_us / 1e3,
                                    timing.work_p99_us / 1e3, timing.work_max_us / 1e3)
      << " (including the work after the command: segmentation of a new frame, preview)\n";
  out << "  deadline misses " << timing.deadline_misses << " of " << timing.cycles
      << fmt(" cycles (%.3f %%; a miss = a cycle that finished later than its scheduled start + one period; worst %.3f ms late)\n",
             100.0 * timing.deadlineMissFraction(), timing.deadline_miss_max_us / 1e3);
  out << "  deadline verdict " << (timing.deadlineMissesWithinTolerance() ? "WITHIN" : "OVER")
      << fmt(" the tolerance of %.1f %% of cycles (timing only: a gap over 3 periods is a halt, counted above; "
             "start lateness p99 %.3f ms, max %.3f ms)\n",
             100.0 * TimingSummary::kDeadlineMissTolerance, timing.start_late_p99_us / 1e3, timing.start_late_max_us / 1e3);
  out << "  frame-to-pose  " << fmt("p50 %.3f ms, p99 %.3f ms, max %.3f ms", timing.frame_to_pose_p50_us / 1e3,
                                    timing.frame_to_pose_p99_us / 1e3, timing.frame_to_pose_max_us / 1e3)
      << " over " << timing.frames << " frames (new frame picked up to its pose handed to the arm; p99 "
      << (timing.frame_to_pose_p99_us <= 2000.0 ? "within" : "OVER") << " the 2 ms target; "
      << fmt("capture-to-command age p99 %.1f ms)\n", timing.frame_age_p99_us / 1e3);
  out << "  range finder   "
      << (range_n ? fmt("mean %.4f m while running the plan (standoff %.2f m)", range_sum_m / range_n, routine->standoff_m)
                  : std::string("no reading"))
      << "\n";
  out << "  tracking error "
      << (track_n ? fmt("mean %.4f m between executed and target while running the plan", track_err_sum_m / track_n)
                  : std::string("n/a"))
      << "\n";
  if (!routine->obstacles.empty())
    out << "  obstacles      canonical target " << (obstacle_entered ? "ENTERED an obstacle" : "never inside an obstacle")
        << fmt(" (closest %.4f canonical units outside an inflated border, sampled at 20 Hz; for ellipses a bound)\n", obstacle_clearance);
  out << "  resident memory " << fmt("%.1f MiB at start (after 2 s warm-up; %.1f MiB at 1 s), ", rss_start_mib, rss_1s_mib)
      << fmt("%.1f MiB at the end of streaming, max %.1f MiB, ", rss_last_mib, rss_max_mib)
      << fmt("%.1f MiB after shutdown\n", rss_end_mib);
  const ArmViewFigures arm_view = engine.armViewFigures();
  const double hidden_fraction =
      arm_view.target_cycles ? static_cast<double>(arm_view.hidden_cycles) / static_cast<double>(arm_view.target_cycles) : 0.0;
  out << "  arm in view    " << (sim_camera ? (camera_options.arm_visible && robot ? "drawn" : "not drawn") : "real camera")
      << ", self-filter " << (self_filter_on ? "on" : "off") << "; " << arm_view.poses_on_robot_pixels << " of "
      << arm_view.poses_judged << " poses fitted on the arm's own pixels"
      << fmt(", target window at least half hidden in %.1f %% of cycles, %.0f window(s) refused for hiding",
             100.0 * hidden_fraction, static_cast<double>(arm_view.hidden_refusals))
      << fmt(", %.0f frame(s) the filter could not filter", static_cast<double>(arm_view.filter_faults))
      << (arm_view.normal_errors ? fmt("; normal error under the tool median %.2f deg over %.0f poses", arm_view.normal_error_median_deg,
                                       static_cast<double>(arm_view.normal_errors))
                                 : std::string("; no truth for the normal error"))
      << "\n";
  if (engine.eventsDropped()) out << "  log events dropped " << engine.eventsDropped() << "\n";
  if (session_id != 0)
    out << "  session        " << session_id << " in " << recorder.storePath() << ": " << recorder.samplesRecorded()
        << fmt(" samples (%.1f per second), ", static_cast<double>(recorder.samplesRecorded()) / std::max(1e-3, streamed_s))
        << recorder.droppedRecords() << " records dropped" << (session_ok ? "" : ", commit failed: " + session_error)
        << "\n";
  else
    out << "  session        not recorded\n";
  // One machine-readable line last, for scripts (the soak, CI checks, a researcher's notebook).
  const double gone_round = tally.lostTo(WashLoss::UnseenDetour) + tally.lostTo(WashLoss::Sensitive);
  char json[1024];
  std::snprintf(json, sizeof json,
                "{\"state\":\"%s\",\"progress\":%.4f,\"washed_fraction\":%.4f,\"skipped_fraction\":%.4f,"
                "\"skipped_unseen_fraction\":%.4f,\"gone_round_unseen_fraction\":%.4f,"
                "\"gone_round_sensitive_fraction\":%.4f,\"gone_round_fraction\":%.4f,\"halts\":%d,"
                "\"rejected_poses\":%llu,\"poses_sent\":%llu,\"streamed_s\":%.3f,\"frame_to_pose_p50_ms\":%.4f,"
                "\"frame_to_pose_p99_ms\":%.4f,\"cycle_p99_ms\":%.4f,\"deadline_miss_fraction\":%.6f,"
                "\"poses_on_robot_pixels\":%llu,\"hidden_fraction\":%.4f,\"normal_error_under_tool_median_deg\":%s",
                end_state.c_str(), final_snap ? final_snap->progress : 0.0, tally.washed, tally.notWashed(),
                tally.lostTo(WashLoss::Unseen), tally.lostTo(WashLoss::UnseenDetour), tally.lostTo(WashLoss::Sensitive),
                gone_round, halts_while_streaming, static_cast<unsigned long long>(engine.safety().rejectedTargets()),
                static_cast<unsigned long long>(engine.commandsSent()), streamed_s, timing.frame_to_pose_p50_us / 1e3,
                timing.frame_to_pose_p99_us / 1e3, timing.cycle_p99_us / 1e3, timing.deadlineMissFraction(),
                static_cast<unsigned long long>(arm_view.poses_on_robot_pixels), hidden_fraction,
                arm_view.normal_errors ? fmt("%.3f", arm_view.normal_error_median_deg).c_str() : "null");
  out << json << ",\"step_coverage\":" << coverage_json << ",\"min_transfer_clearance_m\":"
      << (transferred && std::isfinite(truth_clearance) ? fmt("%.4f", truth_clearance) : std::string("null")) << "}\n";
  std::cout << out.str();
  if (log.is_open()) log << out.str();
  return 0;
}

const bath::cli::Registrar kReg{kName, &runSpec, &runCommand};

}  // namespace
