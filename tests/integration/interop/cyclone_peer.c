/* conbe-interop-cyclone: a Cyclone DDS participant speaking conbe's topics, for the interop test.
 *
 *   conbe-interop-cyclone echo    TYPE COUNT TIMEOUT_S   prints the first COUNT samples received
 *                                                         (exit 0), or exits 1 after TIMEOUT_S
 *   conbe-interop-cyclone publish TYPE COUNT TIMEOUT_S   publishes one sample every 100 ms until
 *                                                         TIMEOUT_S or SIGTERM/SIGINT (exit 0)
 *
 * TYPE: emotion (conbe_msgs EmotionState on rt/conbe/emotion, reliable, transient-local, keep-last 1),
 * joint_targets (conbe_msgs JointTargets on rt/conbe/joint_targets/arm, reliable, volatile,
 * keep-last 1), joint_states (sensor_msgs JointState on rt/conbe/joint_states, reliable,
 * transient-local, keep-last 1): the topics and QoS the conbe components use.
 * The domain is ROS_DOMAIN_ID, as for a ROS 2 node (0 if unset). Only Cyclone's C API is used; the
 * types come from the conbe IDL moved into module dds_ (see ros2_idl.cmake), so the type names are
 * the ROS 2 ones conbe registers: conbe_msgs::msg::dds_::EmotionState_ etc.
 * Every line printed starts with the type, then field=value pairs; lists are comma separated.
 */
#include "conbe_msgs/msg/Emotion.h"
#include "conbe_msgs/msg/JointTargets.h"
#include "sensor_msgs/msg/JointState.h"

#include "dds/dds.h"

#include <inttypes.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static volatile sig_atomic_t stop_requested = 0;
static void on_signal(int signo) {
  (void)signo;
  stop_requested = 1;
}

enum kind { EMOTION, JOINT_TARGETS, JOINT_STATES };

static void print_doubles(const char* name, const double* v, uint32_t n) {
  printf(" %s=", name);
  for (uint32_t i = 0; i < n; ++i) printf("%s%.17g", i ? "," : "", v[i]);
}

static void print_sample(enum kind k, const void* sample) {
  if (k == EMOTION) {
    const conbe_msgs_msg_dds__EmotionState_* m = sample;
    printf("emotion step=%" PRIu64 " expressed=%u", m->step, (unsigned)m->expressed);
    print_doubles("probabilities", m->probabilities, 6);
    printf(" frame_id=%s seq=%" PRIu64 " stamp=%" PRId32 ".%09" PRIu32 "\n", m->frame.header.frame_id, m->frame.seq,
           m->frame.header.stamp.sec, m->frame.header.stamp.nanosec);
  } else if (k == JOINT_TARGETS) {
    const conbe_msgs_msg_dds__JointTargets_* m = sample;
    printf("joint_targets seq=%" PRIu64 " frame_id=%s name=", m->frame.seq, m->frame.header.frame_id);
    for (uint32_t i = 0; i < m->name._length; ++i) printf("%s%s", i ? "," : "", m->name._buffer[i]);
    print_doubles("position_rad", m->position_rad._buffer, m->position_rad._length);
    print_doubles("velocity_rad_s", m->velocity_rad_s._buffer, m->velocity_rad_s._length);
    print_doubles("torque_limit_ratio", m->torque_limit_ratio._buffer, m->torque_limit_ratio._length);
    printf("\n");
  } else {
    const sensor_msgs_msg_dds__JointState_* m = sample;
    printf("joint_states frame_id=%s stamp=%" PRId32 ".%09" PRIu32 " name=", m->header.frame_id, m->header.stamp.sec,
           m->header.stamp.nanosec);
    for (uint32_t i = 0; i < m->name._length; ++i) printf("%s%s", i ? "," : "", m->name._buffer[i]);
    print_doubles("position", m->position._buffer, m->position._length);
    print_doubles("velocity", m->velocity._buffer, m->velocity._length);
    print_doubles("effort", m->effort._buffer, m->effort._length);
    printf("\n");
  }
  fflush(stdout);
}

/* The samples this peer publishes: values a test can recognise, none of them the conbe side's. */
static int publish_one(dds_entity_t writer, enum kind k, uint64_t i) {
  static char frame_id[] = "cyclone";
  if (k == EMOTION) {
    conbe_msgs_msg_dds__EmotionState_ m;
    memset(&m, 0, sizeof m);
    m.frame.header.stamp.sec = 100 + (int32_t)i;
    m.frame.header.stamp.nanosec = 250000000u;
    m.frame.header.frame_id = frame_id;
    m.frame.seq = 1000 + i;
    const double p[6] = {0.0, 0.25, 0.5, 0.0, 0.25, 0.0};
    memcpy(m.probabilities, p, sizeof p);
    m.expressed = 2;
    m.step = 1000 + i;
    return dds_write(writer, &m);
  }
  if (k == JOINT_TARGETS) {
    static char names[2][33] = {"shoulder_pitch", "elbow_yaw_with_a_long_name_32chr"};
    static double position[2] = {0.5, -1.25}, velocity[2] = {1.5, 2.0}, torque[2] = {0.25, 1.0};
    conbe_msgs_msg_dds__JointTargets_ m;
    memset(&m, 0, sizeof m);
    m.frame.header.frame_id = frame_id;
    m.frame.seq = 1000 + i;
    m.name._length = m.name._maximum = 2;
    m.name._buffer = names;
    m.position_rad._length = m.position_rad._maximum = 2;
    m.position_rad._buffer = position;
    m.velocity_rad_s._length = m.velocity_rad_s._maximum = 2;
    m.velocity_rad_s._buffer = velocity;
    m.torque_limit_ratio._length = m.torque_limit_ratio._maximum = 2;
    m.torque_limit_ratio._buffer = torque;
    return dds_write(writer, &m);
  }
  static char n0[] = "head_pan", n1[] = "head_tilt", n2[] = "a_joint_name_longer_than_any_bound_of_conbe_msgs_types";
  static char* names[3] = {n0, n1, n2};
  static double position[3] = {0.125, -0.5, 3.0}, velocity[3] = {0.0, 1.0, -2.0}, effort[3] = {0.75, -0.75, 0.0};
  sensor_msgs_msg_dds__JointState_ m;
  memset(&m, 0, sizeof m);
  m.header.stamp.sec = 200 + (int32_t)i;
  m.header.frame_id = frame_id;
  m.name._length = m.name._maximum = 3;
  m.name._buffer = names;
  m.position._length = m.position._maximum = 3;
  m.position._buffer = position;
  m.velocity._length = m.velocity._maximum = 3;
  m.velocity._buffer = velocity;
  m.effort._length = m.effort._maximum = 3;
  m.effort._buffer = effort;
  return dds_write(writer, &m);
}

static int usage(void) {
  fprintf(stderr, "usage: conbe-interop-cyclone echo|publish emotion|joint_targets|joint_states COUNT TIMEOUT_S\n");
  return 2;
}

int main(int argc, char** argv) {
  if (argc != 5) return usage();
  const int echo = strcmp(argv[1], "echo") == 0;
  if (!echo && strcmp(argv[1], "publish") != 0) return usage();
  enum kind k;
  const dds_topic_descriptor_t* desc;
  const char* topic_name;
  size_t sample_size;
  if (strcmp(argv[2], "emotion") == 0) {
    k = EMOTION, desc = &conbe_msgs_msg_dds__EmotionState__desc, topic_name = "rt/conbe/emotion";
    sample_size = sizeof(conbe_msgs_msg_dds__EmotionState_);
  } else if (strcmp(argv[2], "joint_targets") == 0) {
    k = JOINT_TARGETS, desc = &conbe_msgs_msg_dds__JointTargets__desc, topic_name = "rt/conbe/joint_targets/arm";
    sample_size = sizeof(conbe_msgs_msg_dds__JointTargets_);
  } else if (strcmp(argv[2], "joint_states") == 0) {
    k = JOINT_STATES, desc = &sensor_msgs_msg_dds__JointState__desc, topic_name = "rt/conbe/joint_states";
    sample_size = sizeof(sensor_msgs_msg_dds__JointState_);
  } else {
    return usage();
  }
  const long count = strtol(argv[3], NULL, 10);
  const double timeout_s = strtod(argv[4], NULL);
  const char* domain_env = getenv("ROS_DOMAIN_ID");
  const dds_domainid_t domain = domain_env ? (dds_domainid_t)strtoul(domain_env, NULL, 10) : 0;
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  const dds_entity_t topic = dds_create_topic(participant, desc, topic_name, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "dds_create_topic: %s\n", dds_strretcode(topic));
    dds_delete(participant);
    return 1;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, k == JOINT_TARGETS ? DDS_DURABILITY_VOLATILE : DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, echo ? 16 : 1);
  const dds_entity_t endpoint = echo ? dds_create_reader(participant, topic, qos, NULL)
                                     : dds_create_writer(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (endpoint < 0) {
    fprintf(stderr, "dds_create_%s: %s\n", echo ? "reader" : "writer", dds_strretcode(endpoint));
    dds_delete(participant);
    return 1;
  }
  printf("cyclone %s %s on %s as %s, domain %u\n", argv[1], argv[2], topic_name, desc->m_typename, (unsigned)domain);
  fflush(stdout);

  const dds_time_t deadline = dds_time() + (dds_duration_t)(timeout_s * 1e9);
  int rc = 0;
  if (echo) {
    void* samples[1] = {dds_alloc(sample_size)};
    dds_sample_info_t info[1];
    long received = 0;
    rc = 1;
    while (!stop_requested && dds_time() < deadline) {
      const dds_return_t n = dds_take(endpoint, samples, info, 1, 1);
      if (n < 0) {
        fprintf(stderr, "dds_take: %s\n", dds_strretcode(n));
        break;
      }
      if (n == 0) {
        dds_sleepfor(DDS_MSECS(10));
        continue;
      }
      if (!info[0].valid_data) continue;
      print_sample(k, samples[0]);
      if (++received >= count) {
        rc = 0;
        break;
      }
    }
    if (rc != 0) printf("cyclone echo: %ld of %ld samples before the timeout\n", received, count);
    dds_sample_free(samples[0], desc, DDS_FREE_ALL);
  } else {
    uint64_t i = 0;
    int matched_reported = 0;
    while (!stop_requested && dds_time() < deadline && (count <= 0 || i < (uint64_t)count)) {
      dds_publication_matched_status_t st;
      if (!matched_reported && dds_get_publication_matched_status(endpoint, &st) == 0 && st.current_count > 0) {
        printf("cyclone publish: matched %" PRId32 " reader(s)\n", st.current_count);
        fflush(stdout);
        matched_reported = 1;
      }
      const int w = publish_one(endpoint, k, i++);
      if (w != 0) fprintf(stderr, "dds_write: %s\n", dds_strretcode(w));
      dds_sleepfor(DDS_MSECS(100));
    }
    printf("cyclone publish: %" PRIu64 " samples written\n", i);
    fflush(stdout);
    /* A latched topic's last sample stays available to late readers until the writer goes. */
    while (!stop_requested && dds_time() < deadline) dds_sleepfor(DDS_MSECS(50));
  }
  fflush(stdout);
  dds_delete(participant);
  return rc;
}
