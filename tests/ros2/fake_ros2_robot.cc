// A TurtleBot-like ROS 2 robot for tests, on Eclipse Cyclone DDS (another
// vendor than Umbra's Fast DDS) from the same standard message IDL
// (ros2/idl/ros2_wire.idl, compiled by Cyclone's idlc). It shares no code with
// Umbra: it integrates unicycle (or holonomic) motion from cmd_vel and
// publishes odom, starting at its odometry frame's origin, as a robot does
// when it boots. What it sees goes to stdout, a line per event:
//   wire publication topic=T type=Y reliability=R durability=D
//   wire participant user_data=U
//   moving unix_s=... / stopped unix_s=... (a nonzero Twist after zero ones, and back)
//   odom paused unix_s=... (SIGUSR1 stops its pose, as a dead sensor would)
//   final x=... y=... yaw=... (its odometry at exit)
// With --umbra-domain it also reads Umbra's own umbra_pose topic (Umbra's
// messages.idl through idlc) and reports the last pose of --umbra-id:
//   umbra last_pose id=... x=... y=...
#include <dds/dds.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include "messages.h"
#include "ros2_wire.h"

namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_odom_paused{false};

struct Options {
  int domain = 0;
  std::string ros_namespace = "/robot1";
  double rate_hz = 100.0;
  double odom_rate_hz = 50.0;
  bool holonomic = false;
  bool pose_stamped = false;   // motion capture: PoseStamped on `pose`
  bool twist_stamped = false;  // TwistStamped on cmd_vel
  int umbra_domain = -1;       // where Umbra's own topics are; -1: not read
  int umbra_id = 0;
};

// Umbra's umbra_pose of one robot, read as any vendor's DDS would: the
// partition the bridge writes that robot's poses in.
class UmbraPoseListener {
 public:
  UmbraPoseListener(int domain, int id) : id_(id) {
    participant_ = dds_create_participant(domain, nullptr, nullptr);
    const dds_entity_t topic =
        dds_create_topic(participant_, &umbra_msg_Pose_desc, "umbra_pose", nullptr, nullptr);
    dds_qos_t* qos = dds_create_qos();
    const std::string partition = "umbra_pose_" + std::to_string(id);
    dds_qset_partition1(qos, partition.c_str());
    const dds_entity_t subscriber = dds_create_subscriber(participant_, qos, nullptr);
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
    reader_ = dds_create_reader(subscriber, topic, qos, nullptr);
    dds_delete_qos(qos);
  }
  ~UmbraPoseListener() { dds_delete(participant_); }
  void Poll() {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const int n = dds_take(reader_, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      const auto* pose = static_cast<const umbra_msg_Pose*>(samples[i]);
      if (infos[i].valid_data && pose->id == id_) last_ = *pose, heard_ = true;
    }
    if (n > 0) dds_return_loan(reader_, samples, n);
  }
  void Report() const {
    if (heard_) std::printf("umbra last_pose id=%d x=%.6f y=%.6f\n", last_.id, last_.x, last_.y);
  }

 private:
  int id_;
  dds_entity_t participant_;
  dds_entity_t reader_;
  umbra_msg_Pose last_{};
  bool heard_ = false;
};

double NowS(std::chrono::steady_clock::time_point epoch) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch).count();
}

std::string ReliabilityOf(const dds_qos_t* qos) {
  dds_reliability_kind_t kind;
  dds_duration_t blocking;
  if (!dds_qget_reliability(qos, &kind, &blocking)) return "unset";
  return kind == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort";
}

std::string DurabilityOf(const dds_qos_t* qos) {
  dds_durability_kind_t kind;
  if (!dds_qget_durability(qos, &kind)) return "unset";
  return kind == DDS_DURABILITY_VOLATILE ? "volatile" : "not_volatile";
}

double UnixS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Prints each remote publication on this robot's topics, and each remote
// participant's USER_DATA, once.
class WireReport {
 public:
  WireReport(dds_entity_t participant, std::string prefix) : prefix_(std::move(prefix)) {
    publications_ =
        dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
    participants_ =
        dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
  }
  void Poll() {
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    int n = dds_take(publications_, samples, infos, 8, 8);
    for (int i = 0; i < n; ++i) {
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      if (!infos[i].valid_data || std::string(e->topic_name).rfind(prefix_, 0) != 0) continue;
      const std::string line = std::string("wire publication topic=") + e->topic_name +
                               " type=" + e->type_name + " reliability=" + ReliabilityOf(e->qos) +
                               " durability=" + DurabilityOf(e->qos);
      if (seen_.insert(line).second) std::printf("%s\n", line.c_str());
    }
    if (n > 0) dds_return_loan(publications_, samples, n);
    n = dds_take(participants_, samples, infos, 8, 8);
    for (int i = 0; i < n; ++i) {
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      void* data = nullptr;
      size_t size = 0;
      if (!infos[i].valid_data || !dds_qget_userdata(p->qos, &data, &size) || size == 0) {
        dds_free(data);
        continue;
      }
      const std::string line =
          "wire participant user_data=" + std::string(static_cast<const char*>(data), size);
      dds_free(data);
      if (seen_.insert(line).second) std::printf("%s\n", line.c_str());
    }
    if (n > 0) dds_return_loan(participants_, samples, n);
  }

 private:
  std::string prefix_;
  dds_entity_t publications_;
  dds_entity_t participants_;
  std::set<std::string> seen_;
};

struct Motion {
  double x = 0, y = 0, yaw = 0;   // in the odometry frame
  double vx = 0, vy = 0, wz = 0;  // the last Twist, body frame
};

// The newest command, if one came: returns true and fills `m`.
bool TakeCommand(dds_entity_t reader, bool stamped, Motion* m) {
  void* samples[16] = {};
  dds_sample_info_t infos[16];
  const int n = dds_take(reader, samples, infos, 16, 16);
  bool got = false;
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const geometry_msgs_msg_dds__Twist_* t =
        stamped ? &static_cast<const geometry_msgs_msg_dds__TwistStamped_*>(samples[i])->twist
                : static_cast<const geometry_msgs_msg_dds__Twist_*>(samples[i]);
    m->vx = t->linear.x;
    m->vy = t->linear.y;
    m->wz = t->angular.z;
    got = true;
  }
  if (n > 0) dds_return_loan(reader, samples, n);
  return got;
}

void PublishPose(dds_entity_t writer, const Options& o, const Motion& m) {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch).count();
  std_msgs_msg_dds__Header_ header{
      {static_cast<int32_t>(ns / 1000000000), static_cast<uint32_t>(ns % 1000000000)},
      const_cast<char*>("odom")};
  geometry_msgs_msg_dds__Pose_ pose{{m.x, m.y, 0.0},
                                    {0.0, 0.0, std::sin(m.yaw / 2), std::cos(m.yaw / 2)}};
  if (o.pose_stamped) {
    geometry_msgs_msg_dds__PoseStamped_ stamped{header, pose};
    dds_write(writer, &stamped);
    return;
  }
  nav_msgs_msg_dds__Odometry_ odom{};
  odom.header = header;
  odom.child_frame_id = const_cast<char*>("base_footprint");
  odom.pose.pose = pose;
  odom.twist.twist.linear.x = m.vx;
  odom.twist.twist.linear.y = m.vy;
  odom.twist.twist.angular.z = m.wz;
  dds_write(writer, &odom);
}

int Run(const Options& o) {
  const dds_entity_t participant = dds_create_participant(o.domain, nullptr, nullptr);
  if (participant < 0) {
    std::fprintf(stderr, "cannot create a participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  dds_qos_t* qos = dds_create_qos();  // ROS 2's default
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const std::string base = "rt" + o.ros_namespace + "/";
  const dds_entity_t cmd_topic =
      dds_create_topic(participant,
                       o.twist_stamped ? &geometry_msgs_msg_dds__TwistStamped__desc
                                       : &geometry_msgs_msg_dds__Twist__desc,
                       (base + "cmd_vel").c_str(), nullptr, nullptr);
  const dds_entity_t pose_topic =
      dds_create_topic(participant,
                       o.pose_stamped ? &geometry_msgs_msg_dds__PoseStamped__desc
                                      : &nav_msgs_msg_dds__Odometry__desc,
                       (base + (o.pose_stamped ? "pose" : "odom")).c_str(), nullptr, nullptr);
  const dds_entity_t reader = dds_create_reader(participant, cmd_topic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, pose_topic, qos, nullptr);
  dds_delete_qos(qos);
  if (reader < 0 || writer < 0) {
    std::fprintf(stderr, "cannot create the endpoints\n");
    return 1;
  }
  WireReport wire(participant, base);
  std::unique_ptr<UmbraPoseListener> umbra;
  if (o.umbra_domain >= 0) umbra = std::make_unique<UmbraPoseListener>(o.umbra_domain, o.umbra_id);
  std::printf("fake robot %s up on domain %d\n", o.ros_namespace.c_str(), o.domain);
  std::fflush(stdout);
  const auto epoch = std::chrono::steady_clock::now();
  Motion m;
  bool moving = false, paused_reported = false;
  const double dt_s = 1.0 / o.rate_hz;
  double next_odom_s = 0.0;
  auto next = std::chrono::steady_clock::now();
  while (!g_stop) {
    const double t_s = NowS(epoch);
    if (TakeCommand(reader, o.twist_stamped, &m)) {
      const bool nonzero = m.vx != 0.0 || m.vy != 0.0 || m.wz != 0.0;
      if (nonzero != moving)
        std::printf("%s unix_s=%.3f\n", nonzero ? "moving" : "stopped", UnixS());
      moving = nonzero;
    }
    const double c = std::cos(m.yaw), s = std::sin(m.yaw);
    m.x += (c * m.vx - (o.holonomic ? s * m.vy : 0.0)) * dt_s;
    m.y += (s * m.vx + (o.holonomic ? c * m.vy : 0.0)) * dt_s;
    m.yaw += m.wz * dt_s;
    if (g_odom_paused && !paused_reported) {
      std::printf("odom paused unix_s=%.3f\n", UnixS());
      paused_reported = true;
    }
    if (!g_odom_paused && t_s >= next_odom_s) {
      PublishPose(writer, o, m);
      next_odom_s += 1.0 / o.odom_rate_hz;
    }
    wire.Poll();
    if (umbra) umbra->Poll();
    std::fflush(stdout);
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(dt_s));
    std::this_thread::sleep_until(next);  // the robot's own control period
  }
  std::printf("final x=%.6f y=%.6f yaw=%.6f\n", m.x, m.y, m.yaw);
  if (umbra) umbra->Report();
  dds_delete(participant);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"fake_ros2_robot: a Cyclone DDS unicycle that takes cmd_vel and publishes odom"};
  Options o;
  cli.add_option("--domain", o.domain, "ROS 2 domain id")->check(CLI::Range(0, 232));
  cli.add_option("--namespace", o.ros_namespace, "The robot's ROS namespace, e.g. /robot1");
  cli.add_option("--rate-hz", o.rate_hz, "Integration rate")->check(CLI::PositiveNumber);
  cli.add_option("--odom-rate-hz", o.odom_rate_hz, "Pose publication rate")
      ->check(CLI::PositiveNumber);
  cli.add_flag("--holonomic", o.holonomic, "Take linear.y too (a holonomic base)");
  cli.add_flag("--pose-stamped", o.pose_stamped,
               "Publish geometry_msgs/PoseStamped on `pose` instead of odom");
  cli.add_flag("--twist-stamped", o.twist_stamped, "Take geometry_msgs/TwistStamped on cmd_vel");
  cli.add_option("--umbra-domain", o.umbra_domain, "Also read Umbra's umbra_pose on this domain")
      ->check(CLI::Range(0, 232));
  cli.add_option("--umbra-id", o.umbra_id, "The robot id whose Umbra pose is reported");
  CLI11_PARSE(cli, argc, argv);
  signal(SIGTERM, [](int) { g_stop = true; });
  signal(SIGINT, [](int) { g_stop = true; });
  signal(SIGUSR1, [](int) { g_odom_paused = true; });
  return Run(o);
}
