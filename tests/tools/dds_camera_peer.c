/* bath_dds_camera_peer: a stand-in for a ROS 2 depth camera driver, run as a separate process by
 * the ROS 2 camera tests. Publishes sensor_msgs/Image on rt/<topic> and sensor_msgs/CameraInfo on
 * the sibling rt/.../camera_info with the sensor-data QoS drivers use (best-effort, volatile,
 * keep-last 5, XCDR1). The depth is a fixed pattern the tests can check pixel by pixel:
 * depth(u, v) = 800 + u + 2 v millimetres (16UC1) or the same in metres (32FC1).
 * Optionally listens to the plan (nav_msgs/Path on rt/bathassist/preview_path) and reports it.
 *
 * usage: bath_dds_camera_peer [--domain N] [--topic T] [--encoding E] [--width W] [--height H]
 *   [--info-width W] [--info-height H] [--no-info] [--plumb-bob K1] [--frame-id ID] [--rate HZ]
 *   [--count N] [--linger S] [--listen-path] [--listen-marker | --marker-jazzy] [--print-typehash]
 *   [--frames FILE | --recording DIR [--repeat N] [--loop]]
 * --count frames are sent (0 = until killed); then the peer stays alive for --linger seconds
 * without sending (a stream that stops). With --listen-path it prints "path poses=N frame=F" for
 * the first Path received; with --listen-marker "marker type=T action=A points=N frame=F" for the
 * first region Marker with points (rt/bathassist/region, Humble layout; --marker-jazzy: the Iron /
 * Jazzy layout). --recording DIR publishes
 * the frames of a bathassist recording (docs/recording-format.md) the same way. --frames FILE publishes a recorded sequence instead of the pattern, as
 * 32FC1: FILE holds "BATHF32" and a NUL, uint32 width, height, count, double fx fy cx cy, then
 * count frames of width x height float32 metres (NaN = no return); frame i is stamped i + 1 s and
 * sent --repeat times (default 3: best-effort may lose a large sample); --loop starts again at the
 * end until killed (stamps keep counting). With --print-typehash it prints "endpoint TOPIC USER_DATA" for every
 * remote reader and writer it discovers (the USER_DATA text, where Iron+ puts the type hash). Exit 0, or 2 on bad arguments / DDS set-up failure.
 * Discovery: loopback only, multicast off, unicast peer 127.0.0.1, unless CYCLONEDDS_URI is set. */
#include "peer_camera.h"

#include <dds/dds.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char* kLoopback =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "</Discovery></Domain></CycloneDDS>";

static void stampNow(builtin_interfaces_msg_dds__Time_* t) {
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  t->sec = (int32_t)ts.tv_sec;
  t->nanosec = (uint32_t)ts.tv_nsec;
}

static void sleepSeconds(double s) {
  struct timespec ts;
  ts.tv_sec = (time_t)s;
  ts.tv_nsec = (long)((s - (double)ts.tv_sec) * 1e9);
  nanosleep(&ts, NULL);
}

static void pollPath(dds_entity_t reader, int* reported) {
  void* samples[1] = {NULL};
  dds_sample_info_t info[1];
  while (!*reported && dds_take(reader, samples, info, 1, 1) > 0) {
    if (info[0].valid_data) {
      const nav_msgs_msg_dds__Path_* p = (const nav_msgs_msg_dds__Path_*)samples[0];
      if (p->poses._length > 0) {
        printf("path poses=%u frame=%s\n", p->poses._length, p->header.frame_id);
        fflush(stdout);
        *reported = 1;
      }
    }
    dds_return_loan(reader, samples, 1);
  }
}

/* A reader of one of the plan topics: reliable, keep-last 1, XCDR1 (a negative handle on failure). */
static dds_entity_t planReader(dds_entity_t pp, const dds_topic_descriptor_t* desc, const char* name) {
  const dds_entity_t topic = dds_create_topic(pp, desc, name, NULL, NULL);
  if (topic < 0) return topic;
  dds_qos_t* rq = dds_create_qos();
  dds_qset_reliability(rq, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(rq, DDS_HISTORY_KEEP_LAST, 1);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(rq, 1, &xcdr1);
  const dds_entity_t reader = dds_create_reader(pp, topic, rq, NULL);
  dds_delete_qos(rq);
  return reader;
}

/* Reports the first region Marker with points; `jazzy` = the sample has the Iron / Jazzy layout. */
static void pollMarker(dds_entity_t reader, int jazzy, int* reported) {
  void* samples[1] = {NULL};
  dds_sample_info_t info[1];
  while (!*reported && dds_take(reader, samples, info, 1, 1) > 0) {
    if (info[0].valid_data) {
      const visualization_msgs_msg_dds__Marker_* h = (const visualization_msgs_msg_dds__Marker_*)samples[0];
      const peer_jazzy_Marker_* j = (const peer_jazzy_Marker_*)samples[0];
      const uint32_t n = jazzy ? j->points._length : h->points._length;
      const geometry_msgs_msg_dds__Point_* p = jazzy ? j->points._buffer : h->points._buffer;
      if (n > 0) {
        const int closed = p[0].x == p[n - 1].x && p[0].y == p[n - 1].y && p[0].z == p[n - 1].z;
        printf("marker type=%d action=%d points=%u frame=%s ns=%s closed=%d text=\"%s\"\n", jazzy ? j->type : h->type,
               jazzy ? j->action : h->action, n, jazzy ? j->header.frame_id : h->header.frame_id,
               jazzy ? j->ns : h->ns, closed, jazzy ? j->text : h->text);
        fflush(stdout);
        *reported = 1;
      }
    }
    dds_return_loan(reader, samples, 1);
  }
}

/* Reads a bathassist recording folder (manifest.txt + raw float32 frames) into *frames. */
static int readRecording(const char* dir, unsigned* width, unsigned* height, uint32_t* count, double k[4],
                         float** frames) {
  char path[4096];
  snprintf(path, sizeof path, "%s/manifest.txt", dir);
  FILE* manifest = fopen(path, "r");
  if (!manifest) return 0;
  char line[8192], file[4096];
  char* names[4096];
  uint32_t n = 0;
  while (fgets(line, sizeof line, manifest)) {
    unsigned long long index, sequence, time_ns;
    if (sscanf(line, "width %u", width) == 1 || sscanf(line, "height %u", height) == 1 ||
        sscanf(line, "fx %lf", &k[0]) == 1 || sscanf(line, "fy %lf", &k[1]) == 1 || sscanf(line, "cx %lf", &k[2]) == 1 ||
        sscanf(line, "cy %lf", &k[3]) == 1)
      continue;
    if (sscanf(line, "frame %llu %llu %llu %4095s", &index, &sequence, &time_ns, file) == 4 && n < 4096) {
      names[n] = malloc(strlen(file) + 1);
      strcpy(names[n++], file);
    }
  }
  fclose(manifest);
  const size_t px = (size_t)*width * *height;
  if (n == 0 || px == 0) return 0;
  *frames = malloc(px * n * 4);
  int ok = *frames != NULL;
  for (uint32_t i = 0; i < n; ++i) {
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    FILE* in = ok ? fopen(path, "rb") : NULL;
    ok = in && fread(*frames + px * i, 4, px, in) == px;
    if (in) fclose(in);
    free(names[i]);
  }
  *count = n;
  return ok;
}

/* Prints the topic and USER_DATA of every endpoint discovered on the built-in topic `reader`. */
static void pollEndpoints(dds_entity_t reader) {
  void* samples[8] = {NULL};
  dds_sample_info_t info[8];
  dds_return_t n;
  while ((n = dds_take(reader, samples, info, 8, 8)) > 0) {
    for (int i = 0; i < n; ++i) {
      if (!info[i].valid_data) continue;
      const dds_builtintopic_endpoint_t* e = (const dds_builtintopic_endpoint_t*)samples[i];
      void* ud = NULL;
      size_t sz = 0;
      if (e->qos && dds_qget_userdata(e->qos, &ud, &sz) && ud != NULL) {
        printf("endpoint %s %.*s\n", e->topic_name, (int)sz, (const char*)ud);
        dds_free(ud);
      } else {
        printf("endpoint %s (no user data)\n", e->topic_name);
      }
      fflush(stdout);
    }
    dds_return_loan(reader, samples, n);
  }
}

int main(int argc, char** argv) {
  int domain = 0, no_info = 0, listen_path = 0, listen_marker = 0, marker_jazzy = 0, print_typehash = 0, loop = 0;
  const char* topic = "/camera/depth/image_rect_raw";
  const char* encoding = "16UC1";
  const char* frame_id = "camera_depth_optical_frame";
  unsigned width = 64, height = 48, info_width = 0, info_height = 0;
  double k1 = 0.0, rate = 30.0, linger_s = 0.0;
  long count = 0, repeat = 3;
  const char* frames_path = NULL;
  const char* recording_dir = NULL;
  for (int i = 1; i < argc; ++i) {
    const int v = i + 1 < argc;
    if (!strcmp(argv[i], "--domain") && v) domain = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--topic") && v) topic = argv[++i];
    else if (!strcmp(argv[i], "--encoding") && v) encoding = argv[++i];
    else if (!strcmp(argv[i], "--width") && v) width = (unsigned)atoi(argv[++i]);
    else if (!strcmp(argv[i], "--height") && v) height = (unsigned)atoi(argv[++i]);
    else if (!strcmp(argv[i], "--info-width") && v) info_width = (unsigned)atoi(argv[++i]);
    else if (!strcmp(argv[i], "--info-height") && v) info_height = (unsigned)atoi(argv[++i]);
    else if (!strcmp(argv[i], "--no-info")) no_info = 1;
    else if (!strcmp(argv[i], "--plumb-bob") && v) k1 = atof(argv[++i]);
    else if (!strcmp(argv[i], "--frame-id") && v) frame_id = argv[++i];
    else if (!strcmp(argv[i], "--rate") && v) rate = atof(argv[++i]);
    else if (!strcmp(argv[i], "--count") && v) count = atol(argv[++i]);
    else if (!strcmp(argv[i], "--linger") && v) linger_s = atof(argv[++i]);
    else if (!strcmp(argv[i], "--listen-path")) listen_path = 1;
    else if (!strcmp(argv[i], "--listen-marker")) listen_marker = 1;
    else if (!strcmp(argv[i], "--marker-jazzy")) listen_marker = marker_jazzy = 1;
    else if (!strcmp(argv[i], "--recording") && v) recording_dir = argv[++i];
    else if (!strcmp(argv[i], "--print-typehash")) print_typehash = 1;
    else if (!strcmp(argv[i], "--frames") && v) frames_path = argv[++i];
    else if (!strcmp(argv[i], "--repeat") && v) repeat = atol(argv[++i]);
    else if (!strcmp(argv[i], "--loop")) loop = 1;
    else {
      fprintf(stderr, "bath_dds_camera_peer: unknown argument: %s\n", argv[i]);
      return 2;
    }
  }
  float* recorded = NULL;
  uint32_t recorded_n = 0;
  double recorded_k[4] = {0, 0, 0, 0};
  if (frames_path) {
    FILE* in = fopen(frames_path, "rb");
    char magic[8];
    uint32_t dims[3];
    if (!in || fread(magic, 1, 8, in) != 8 || memcmp(magic, "BATHF32", 8) != 0 || fread(dims, 4, 3, in) != 3 ||
        fread(recorded_k, 8, 4, in) != 4) {
      fprintf(stderr, "bath_dds_camera_peer: %s: not a BATHF32 file\n", frames_path);
      return 2;
    }
    width = dims[0];
    height = dims[1];
    recorded_n = dims[2];
    recorded = malloc((size_t)width * height * recorded_n * 4);
    if (!recorded || fread(recorded, 4, (size_t)width * height * recorded_n, in) != (size_t)width * height * recorded_n) {
      fprintf(stderr, "bath_dds_camera_peer: %s: truncated\n", frames_path);
      return 2;
    }
    fclose(in);
    encoding = "32FC1";
  }
  if (recording_dir) {
    if (!readRecording(recording_dir, &width, &height, &recorded_n, recorded_k, &recorded)) {
      fprintf(stderr, "bath_dds_camera_peer: %s: not a readable bathassist recording\n", recording_dir);
      return 2;
    }
    encoding = "32FC1";
  }
  if (info_width == 0) info_width = width;
  if (info_height == 0) info_height = height;
  const char* uri = getenv("CYCLONEDDS_URI");
  if (uri == NULL || *uri == '\0') {
    const dds_entity_t dom = dds_create_domain((dds_domainid_t)domain, kLoopback);
    if (dom < 0) {
      fprintf(stderr, "bath_dds_camera_peer: cannot create domain %d: %s\n", domain, dds_strretcode(dom));
      return 2;
    }
  }
  const dds_entity_t pp = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, "bath_dds_camera_peer: cannot create participant: %s\n", dds_strretcode(pp));
    return 2;
  }
  char image_name[256], info_name[256];
  snprintf(image_name, sizeof image_name, "rt%s", topic);
  snprintf(info_name, sizeof info_name, "rt%s", topic);
  char* slash = strrchr(info_name, '/');
  if (slash) snprintf(slash + 1, sizeof info_name - (size_t)(slash + 1 - info_name), "camera_info");
  const dds_entity_t image_topic = dds_create_topic(pp, &sensor_msgs_msg_dds__Image__desc, image_name, NULL, NULL);
  const dds_entity_t info_topic = dds_create_topic(pp, &sensor_msgs_msg_dds__CameraInfo__desc, info_name, NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 5);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t image_writer = dds_create_writer(pp, image_topic, qos, NULL);
  const dds_entity_t info_writer = dds_create_writer(pp, info_topic, qos, NULL);
  dds_entity_t path_reader = 0, marker_reader = 0;
  if (listen_path) path_reader = planReader(pp, &nav_msgs_msg_dds__Path__desc, "rt/bathassist/preview_path");
  /* The Jazzy layout under the ROS 2 type name: a copy of its descriptor with that name. */
  const dds_topic_descriptor_t* j = &peer_jazzy_Marker__desc;
  const dds_topic_descriptor_t jazzy_desc = {j->m_size, j->m_align, j->m_flagset, j->m_nkeys,
                                             visualization_msgs_msg_dds__Marker__desc.m_typename, j->m_keys, j->m_nops,
                                             j->m_ops, j->m_meta, j->type_information, j->type_mapping,
                                             j->restrict_data_representation};
  if (listen_marker)
    marker_reader = planReader(pp, marker_jazzy ? &jazzy_desc : &visualization_msgs_msg_dds__Marker__desc,
                               "rt/bathassist/region");
  dds_delete_qos(qos);
  dds_entity_t subs_reader = 0, pubs_reader = 0;
  if (print_typehash) {
    subs_reader = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL);
    pubs_reader = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  }
  if (image_writer < 0 || info_writer < 0 || path_reader < 0 || marker_reader < 0) {
    fprintf(stderr, "bath_dds_camera_peer: cannot create the writers or the reader\n");
    return 2;
  }
  const int is_float = strcmp(encoding, "32FC1") == 0;
  const unsigned bpp = is_float ? 4u : (strcmp(encoding, "rgb8") == 0 || strcmp(encoding, "bgr8") == 0 || strcmp(encoding, "8UC3") == 0 ? 3u : 2u);
  const unsigned step = width * bpp;
  uint8_t* data = calloc((size_t)step * height, 1);
  for (unsigned v = 0; v < height; ++v)
    for (unsigned u = 0; u < width; ++u) {
      const unsigned mm = 800u + u + 2u * v;
      uint8_t* px = data + (size_t)v * step + (size_t)u * bpp;
      if (is_float) {
        const float m = (float)mm * 1e-3f;
        memcpy(px, &m, 4);
      } else if (bpp == 2) {
        const uint16_t d = (uint16_t)mm;
        memcpy(px, &d, 2);
      } else {
        px[0] = px[1] = px[2] = (uint8_t)(mm & 0xff);
      }
    }
  sensor_msgs_msg_dds__Image_ image;
  memset(&image, 0, sizeof image);
  image.header.frame_id = (char*)frame_id;
  image.width = width;
  image.height = height;
  image.encoding = (char*)encoding;
  image.is_bigendian = 0;
  image.step = step;
  image.data._buffer = data;
  image.data._length = image.data._maximum = step * height;
  sensor_msgs_msg_dds__CameraInfo_ info;
  memset(&info, 0, sizeof info);
  info.header.frame_id = (char*)frame_id;
  info.width = info_width;
  info.height = info_height;
  info.distortion_model = "plumb_bob";
  double d[5] = {k1, 0.0, 0.0, 0.0, 0.0};
  info.d._buffer = d;
  info.d._length = info.d._maximum = 5;
  const double f = 0.9 * (double)info_width, cx = 0.5 * (double)info_width - 0.5, cy = 0.5 * (double)info_height - 0.5;
  double k[9] = {f, 0, cx, 0, f, cy, 0, 0, 1};
  if (recorded) {
    k[0] = recorded_k[0];
    k[4] = recorded_k[1];
    k[2] = recorded_k[2];
    k[5] = recorded_k[3];
  }
  memcpy(info.k, k, sizeof k);
  info.r[0] = info.r[4] = info.r[8] = 1.0;
  const double p[12] = {k[0], 0, k[2], 0, 0, k[4], k[5], 0, 0, 0, 1, 0};
  memcpy(info.p, p, sizeof p);

  int reported = 0, marker_reported = 0;
  if (recorded) {
    long sent = 0;
    do {
      for (uint32_t i = 0; i < recorded_n; ++i, ++sent)
        for (long r = 0; r < repeat; ++r) {
          image.header.stamp.sec = (int32_t)(sent + 1);
          image.header.stamp.nanosec = 0;
          info.header.stamp = image.header.stamp;
          image.data._buffer = (uint8_t*)(recorded + (size_t)i * width * height);
          dds_write(info_writer, &info);
          dds_write(image_writer, &image);
          if (listen_path) pollPath(path_reader, &reported);
          if (listen_marker) pollMarker(marker_reader, marker_jazzy, &marker_reported);
          sleepSeconds(1.0 / rate);
        }
    } while (loop);
    count = -1;  /* the pattern loop below sends nothing */
  }
  for (long i = 0; count == 0 || i < count; ++i) {
    stampNow(&image.header.stamp);
    info.header.stamp = image.header.stamp;
    if (!no_info) dds_write(info_writer, &info);
    dds_write(image_writer, &image);
    if (listen_path) pollPath(path_reader, &reported);
    if (listen_marker) pollMarker(marker_reader, marker_jazzy, &marker_reported);
    if (print_typehash) {
      pollEndpoints(subs_reader);
      pollEndpoints(pubs_reader);
    }
    sleepSeconds(1.0 / rate);
  }
  for (double t = 0.0; t < linger_s; t += 0.01) {
    if (listen_path) pollPath(path_reader, &reported);
    if (listen_marker) pollMarker(marker_reader, marker_jazzy, &marker_reported);
    if (print_typehash) {
      pollEndpoints(subs_reader);
      pollEndpoints(pubs_reader);
    }
    sleepSeconds(0.01);
  }
  free(data);
  free(recorded);
  dds_delete(pp);
  return 0;
}
