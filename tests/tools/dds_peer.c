/* bath_dds_peer: a stand-in for a ROS 2 node, run as a separate process by the DDS tests.
 * Subscribes to the target pose (geometry_msgs/PoseStamped on rt/bathassist/target_pose),
 * checks every sample (frame id, finite position, unit quaternion, system-clock stamp within 2 s),
 * and behaves like an arm that tracks perfectly: every 10 ms it publishes its executed pose on
 * rt/bathassist/executed_pose -- its start pose (0, 0, 0.5) until a target arrives, then the
 * newest target.
 *
 * usage: bath_dds_peer [--domain N] [--frame-id ID] [--count N] [--lost-timeout S] [--start-timeout S]
 * Exit codes: 0 = received --count valid poses; 1 = some pose failed a check; 3 = the publisher went
 * silent for --lost-timeout (default 0.5 s) after the first pose ("publisher lost"); 4 = nothing
 * arrived within --start-timeout (default 20 s); 2 = bad arguments or DDS set-up failure.
 * Discovery: loopback only, multicast off, unicast peer 127.0.0.1, unless CYCLONEDDS_URI is set. */
#include "peer_pose_stamped.h"

#include <dds/dds.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char* kLoopback =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "</Discovery></Domain></CycloneDDS>";

static double monotonicSeconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double systemSeconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char** argv) {
  int domain = 0;
  const char* frame_id = "base_link";
  long count = 200;
  double lost_timeout_s = 0.5, start_timeout_s = 20.0;
  for (int i = 1; i < argc; ++i) {
    const int has_value = i + 1 < argc;
    if (!strcmp(argv[i], "--domain") && has_value) domain = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--frame-id") && has_value) frame_id = argv[++i];
    else if (!strcmp(argv[i], "--count") && has_value) count = atol(argv[++i]);
    else if (!strcmp(argv[i], "--lost-timeout") && has_value) lost_timeout_s = atof(argv[++i]);
    else if (!strcmp(argv[i], "--start-timeout") && has_value) start_timeout_s = atof(argv[++i]);
    else {
      fprintf(stderr, "bath_dds_peer: unknown argument: %s\n", argv[i]);
      return 2;
    }
  }
  const char* uri = getenv("CYCLONEDDS_URI");
  dds_entity_t dom = 0;
  if (uri == NULL || *uri == '\0') {
    dom = dds_create_domain((dds_domainid_t)domain, kLoopback);
    if (dom < 0) {
      fprintf(stderr, "bath_dds_peer: cannot create domain %d: %s\n", domain, dds_strretcode(dom));
      return 2;
    }
  }
  const dds_entity_t pp = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, "bath_dds_peer: cannot create participant: %s\n", dds_strretcode(pp));
    return 2;
  }
  const dds_entity_t target_topic =
      dds_create_topic(pp, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/bathassist/target_pose", NULL, NULL);
  const dds_entity_t executed_topic =
      dds_create_topic(pp, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/bathassist/executed_pose", NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t reader = dds_create_reader(pp, target_topic, qos, NULL);
  const dds_entity_t writer = dds_create_writer(pp, executed_topic, qos, NULL);
  dds_delete_qos(qos);
  if (target_topic < 0 || executed_topic < 0 || reader < 0 || writer < 0) {
    fprintf(stderr, "bath_dds_peer: cannot create topics, reader or writer\n");
    return 2;
  }
  printf("bath_dds_peer: listening on domain %d\n", domain);
  fflush(stdout);

  geometry_msgs_msg_dds__PoseStamped_ executed;
  memset(&executed, 0, sizeof executed);
  executed.pose.position.z = 0.5;
  executed.pose.orientation.w = 1.0;
  char executed_frame[128];
  snprintf(executed_frame, sizeof executed_frame, "%s", frame_id);
  executed.header.frame_id = executed_frame;
  double t_published = 0.0;
  long received = 0, invalid = 0;
  const double t_start = monotonicSeconds();
  double t_last = 0.0;
  int code = 0;
  while (1) {
    void* samples[16] = {0};
    dds_sample_info_t infos[16];
    const int n = dds_take(reader, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const geometry_msgs_msg_dds__PoseStamped_* m = samples[i];
      const double qn = sqrt(m->pose.orientation.x * m->pose.orientation.x + m->pose.orientation.y * m->pose.orientation.y +
                             m->pose.orientation.z * m->pose.orientation.z + m->pose.orientation.w * m->pose.orientation.w);
      const double stamp = (double)m->header.stamp.sec + 1e-9 * (double)m->header.stamp.nanosec;
      const int ok = m->header.frame_id && !strcmp(m->header.frame_id, frame_id) && isfinite(m->pose.position.x) &&
                     isfinite(m->pose.position.y) && isfinite(m->pose.position.z) && fabs(qn - 1.0) < 1e-6 &&
                     fabs(stamp - systemSeconds()) < 2.0;
      if (!ok) {
        ++invalid;
        fprintf(stderr, "bath_dds_peer: bad pose: frame \"%s\", position (%g, %g, %g), |q| %g, stamp age %.3f s\n",
                m->header.frame_id ? m->header.frame_id : "", m->pose.position.x, m->pose.position.y,
                m->pose.position.z, qn, systemSeconds() - stamp);
      }
      ++received;
      t_last = monotonicSeconds();
      executed.pose = m->pose;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    const double now = monotonicSeconds();
    if (now - t_published >= 0.01) {
      const double t = systemSeconds();
      executed.header.stamp.sec = (int32_t)t;
      executed.header.stamp.nanosec = (uint32_t)((t - floor(t)) * 1e9);
      dds_write(writer, &executed);
      t_published = now;
    }
    if (count > 0 && received >= count) {
      code = invalid ? 1 : 0;
      break;
    }
    if (received > 0 && now - t_last > lost_timeout_s) {
      printf("bath_dds_peer: publisher lost after %ld poses (silent for %.2f s)\n", received, now - t_last);
      code = 3;
      break;
    }
    if (received == 0 && now - t_start > start_timeout_s) {
      printf("bath_dds_peer: no pose within %.1f s\n", start_timeout_s);
      code = 4;
      break;
    }
    dds_sleepfor(DDS_MSECS(2));
  }
  printf("bath_dds_peer: received %ld poses, %ld invalid\n", received, invalid);
  fflush(stdout);
  dds_delete(pp);
  if (dom > 0) dds_delete(dom);
  return code;
}
