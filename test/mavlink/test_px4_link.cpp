// Px4Link against a scripted PX4-like peer (frames built and read with the codec, whose bytes
// test_node_mavlink checks against node-mavlink): the frame conventions, the link watchdog, the
// arming check and the OFFBOARD/arm handshake, the MC_*RATE_K writes (threshold, rate, bounds,
// confirmation, retry, giving up), their restoring, and the telemetry's conversion to ENU/FLU.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <memory>

#include "flyaware/mavlink/offboard_rates.h"
#include "flyaware/mavlink/px4_link.h"
#include "flyaware/mavlink/px4_vehicle.h"
#include "flyaware/mavlink/transport.h"

namespace flyaware::px4 {
namespace {

using mavlink::Fields;
using mavlink::Frame;

Eigen::Quaterniond yawPitchRoll(double yaw, double pitch, double roll) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

double angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

// A PX4-like peer: heartbeat with its arming and mode, MC_*RATE_K it answers with PARAM_VALUE
// (or not, or with another value), COMMAND_ACK for the commands.
struct Peer {
  std::map<std::string, float> params{
      {"MC_ROLLRATE_K", 1.0f}, {"MC_PITCHRATE_K", 1.0f}, {"MC_YAWRATE_K", 1.0f}};
  bool armed = false, offboard = false;
  bool answer_params = true, refuse_writes = false;
  std::uint8_t result = 0;  // MAV_RESULT of every COMMAND_ACK
  mavlink::FrameParser parser;
  std::vector<Frame> seen;
  std::uint8_t seq = 0;

  std::vector<std::uint8_t> send(const char* name, const Fields& f) {
    return mavlink::encodeFrame(*mavlink::find(name), f, seq++, 1, 1);
  }
  std::vector<std::uint8_t> heartbeat() {
    Fields f;
    f.numbers["type"] = {2};
    f.numbers["autopilot"] = {12};
    f.numbers["base_mode"] = {double((armed ? 128 : 0) | 1)};
    f.numbers["custom_mode"] = {double(offboard ? (6u << 16) : (1u << 16))};
    f.numbers["system_status"] = {4};
    return send("HEARTBEAT", f);
  }
  std::vector<std::uint8_t> paramValue(const std::string& id) {
    Fields f;
    f.text["param_id"] = id;
    f.numbers["param_value"] = {params[id]};
    f.numbers["param_type"] = {9};
    return send("PARAM_VALUE", f);
  }
  // The peer's answers to the link's bytes.
  std::vector<std::uint8_t> answer(const std::vector<std::uint8_t>& bytes) {
    std::vector<std::uint8_t> out;
    for (const Frame& fr : parser.feed(bytes)) {
      seen.push_back(fr);
      const mavlink::MessageDef* def = mavlink::find(fr.msgid);
      const Fields f = mavlink::decodePayload(*def, fr.payload);
      std::vector<std::uint8_t> a;
      if (def->name == "PARAM_REQUEST_READ" && answer_params) {
        a = paramValue(f.text.at("param_id"));
      } else if (def->name == "PARAM_SET" && answer_params) {
        if (!refuse_writes)
          params[f.text.at("param_id")] = static_cast<float>(f.numbers.at("param_value")[0]);
        a = paramValue(f.text.at("param_id"));
      } else if (def->name == "COMMAND_LONG") {
        const int cmd = static_cast<int>(f.numbers.at("command")[0]);
        if (result == 0 && cmd == 400)
          armed = f.numbers.at("param1")[0] > 0.5;
        if (result == 0 && cmd == 176)
          offboard = f.numbers.at("param2")[0] == 6;
        Fields ack;
        ack.numbers["command"] = {double(cmd)};
        ack.numbers["result"] = {double(result)};
        a = send("COMMAND_ACK", ack);
      }
      out.insert(out.end(), a.begin(), a.end());
    }
    return out;
  }
  int count(const std::string& name) const {
    int n = 0;
    for (const Frame& f : seen)
      n += mavlink::find(f.msgid)->name == name;
    return n;
  }
};

// Runs link and peer for `seconds` at 100 Hz from `t`, the peer sending a heartbeat at 1 Hz and
// an IMU sample every step while `alive`; the onboard inputs marked every step when `inputs`.
struct Bench {
  LinkConfig config;
  Px4Link link{config};
  Peer peer;
  long step = 0;  // of 10 ms
  double t = 0.0;
  bool alive = true, inputs = true;

  void run(double seconds) {
    for (const long end = step + std::lround(seconds / 0.01); step < end; t = 0.01 * ++step) {
      if (alive) {
        if (step % 100 == 0)
          link.receive(peer.heartbeat(), t);
        Fields imu;
        imu.numbers["time_usec"] = {std::floor(1e6 * t)};
        imu.numbers["zacc"] = {-9.81};
        link.receive(peer.send("HIGHRES_IMU", imu), t);
      }
      if (inputs) {
        link.markSetpoint(t);
        link.markMocap(t);
      }
      const auto out = link.poll(t);
      const auto answer = peer.answer(out);
      if (alive)
        link.receive(answer, t);
    }
  }
};

TEST(Px4Frames, VectorsAndAttitudesSwapAxesAsRep103AndPx4Define) {
  EXPECT_TRUE(enuToNed({1, 2, 3}).isApprox(Eigen::Vector3d(2, 1, -3)));
  EXPECT_TRUE(fluToFrd({1, 2, 3}).isApprox(Eigen::Vector3d(1, -2, -3)));
  // Level, nose east (ENU yaw 0) is NED yaw +90 deg; nose north is NED yaw 0.
  EXPECT_LT(angle(enuFluToNedFrd(Eigen::Quaterniond::Identity()), yawPitchRoll(M_PI / 2, 0, 0)),
            1e-12);
  EXPECT_LT(angle(enuFluToNedFrd(yawPitchRoll(M_PI / 2, 0, 0)), Eigen::Quaterniond::Identity()),
            1e-12);
  // A body vector maps to the same world direction in both conventions.
  const Eigen::Quaterniond q = yawPitchRoll(0.7, -0.2, 0.3);
  const Eigen::Vector3d b(0.3, -1.2, 2.0);
  EXPECT_TRUE((enuFluToNedFrd(q) * fluToFrd(b)).isApprox(enuToNed(q * b), 1e-12));
  EXPECT_LT(angle(nedFrdToEnuFlu(enuFluToNedFrd(q)), q), 1e-12);
}

TEST(Px4Link, SendsHeartbeatsAndReadsTheGainsItWillRestore) {
  Bench b;
  b.run(3.0);
  EXPECT_TRUE(b.link.status().link_alive);
  EXPECT_GE(b.peer.count("HEARTBEAT"), 3);
  EXPECT_EQ(b.peer.count("PARAM_REQUEST_READ"), 3);
  EXPECT_TRUE(b.link.status().gains_known);
  const mavlink::Frame& hb = b.peer.seen.front();
  EXPECT_EQ(hb.sysid, 1);
  EXPECT_EQ(hb.compid, 191);
}

TEST(Px4Link, SilentLinkTriggersTheWatchdog) {
  Bench b;
  b.run(2.01);  // the last heartbeat at t = 2 s
  ASSERT_TRUE(b.link.status().link_alive);
  b.alive = false;
  b.run(1.0);
  EXPECT_TRUE(b.link.status().link_alive) << "lost before link_timeout_s";
  b.run(1.5);
  EXPECT_FALSE(b.link.status().link_alive);
  EXPECT_EQ(b.link.status().link_losses, 1u);
  EXPECT_NE(b.link.status().error.find("link lost"), std::string::npos);
  EXPECT_FALSE(b.link.armBlocker(b.t).empty());
  b.alive = true;
  b.run(1.0);
  EXPECT_TRUE(b.link.status().link_alive);
}

TEST(Px4Link, ArmsAndSwitchesToOffboardOnlyWhenEveryInputIsAlive) {
  Bench b;
  b.inputs = false;
  b.run(2.0);
  EXPECT_FALSE(b.link.requestOffboard(b.t));
  EXPECT_NE(b.link.status().error.find("attitude setpoint"), std::string::npos);
  b.inputs = true;
  b.run(0.1);
  ASSERT_TRUE(b.link.requestOffboard(b.t)) << b.link.status().error;
  b.run(2.0);
  EXPECT_TRUE(b.peer.armed);
  EXPECT_TRUE(b.peer.offboard);
  EXPECT_TRUE(b.link.status().armed);
  EXPECT_TRUE(b.link.status().offboard);
  b.link.requestLand(b.t);
  b.run(0.5);
  EXPECT_GE(b.peer.count("COMMAND_LONG"), 3);
}

TEST(Px4Link, RefusedCommandIsReportedAndNotRetried) {
  Bench b;
  b.peer.result = 4;  // MAV_RESULT_FAILED
  b.run(1.0);
  ASSERT_TRUE(b.link.requestOffboard(b.t));
  b.run(2.0);
  EXPECT_EQ(b.peer.count("COMMAND_LONG"), 1);
  EXPECT_FALSE(b.peer.armed);
  EXPECT_NE(b.link.status().error.find("refused command 176"), std::string::npos);
}

TEST(Px4Link, WritesGainsBeyondTheThresholdAtABoundedRateWithinTheBounds) {
  Bench b;
  b.run(1.0);
  b.link.setRateGains({2.6, 2.8, 9.0}, b.t);
  b.run(0.5);
  EXPECT_FLOAT_EQ(b.peer.params["MC_ROLLRATE_K"], 2.6f);
  EXPECT_FLOAT_EQ(b.peer.params["MC_PITCHRATE_K"], 2.8f);
  EXPECT_FLOAT_EQ(b.peer.params["MC_YAWRATE_K"], 1.61f);  // kk_bounds
  EXPECT_EQ(b.link.status().param_writes, 3u);
  EXPECT_TRUE(b.link.status().kk_written.isApprox(Eigen::Vector3d(2.6, 2.8, 1.61), 1e-6));
  const int sets = b.peer.count("PARAM_SET");
  b.link.setRateGains({2.61, 2.8, 1.61}, b.t);  // 0.4 %: below the threshold
  b.run(0.5);
  EXPECT_EQ(b.peer.count("PARAM_SET"), sets);
  // A gain that changes every step is written at most once per kk_min_period_s.
  for (int i = 0; i < 100; ++i) {
    b.link.setRateGains({1.0 + 0.02 * i, 2.8, 1.61}, b.t);
    b.run(0.01);
  }
  EXPECT_LE(b.peer.count("PARAM_SET") - sets, 1.0 / b.config.kk_min_period_s + 1);
  EXPECT_GE(b.peer.count("PARAM_SET") - sets, 4);
}

TEST(Px4Link, UnconfirmedWriteIsRetriedThenGivenUpWithAnError) {
  Bench b;
  b.run(1.0);
  b.peer.refuse_writes = true;  // PX4 answers with the value it keeps
  b.link.setRateGains({2.0, 1.0, 1.0}, b.t);
  b.run(2.0);
  EXPECT_EQ(b.peer.count("PARAM_SET"), b.config.param_tries);
  EXPECT_EQ(b.link.status().param_retries, std::uint64_t(b.config.param_tries - 1));
  EXPECT_EQ(b.link.status().param_failures, 1u);
  EXPECT_NE(b.link.status().error.find("MC_ROLLRATE_K"), std::string::npos);
  EXPECT_DOUBLE_EQ(b.link.status().kk_written.x(), 1.0);  // what PX4 flies
  b.run(2.0);
  EXPECT_EQ(b.peer.count("PARAM_SET"), b.config.param_tries) << "the same value is not retried";
  // Unanswered (PX4 silent on parameters): the same, after its timeouts.
  b.peer.answer_params = false;
  b.link.setRateGains({3.0, 1.0, 1.0}, b.t);
  b.run(2.0);
  EXPECT_EQ(b.link.status().param_failures, 2u);
}

TEST(Px4Link, RestoresTheGainsItFound) {
  Bench b;
  b.peer.params["MC_PITCHRATE_K"] = 1.25f;  // an operator's tuning
  b.run(1.0);
  b.link.setRateGains({2.5, 3.0, 1.5}, b.t);
  b.run(0.5);
  EXPECT_FLOAT_EQ(b.peer.params["MC_PITCHRATE_K"], 3.0f);
  b.link.restoreGains(b.t);
  b.link.setRateGains({2.0, 2.0, 1.2}, b.t);  // ignored while restoring
  EXPECT_FALSE(b.link.restoreDone());
  b.run(0.5);
  EXPECT_TRUE(b.link.restoreDone());
  EXPECT_FLOAT_EQ(b.peer.params["MC_ROLLRATE_K"], 1.0f);
  EXPECT_FLOAT_EQ(b.peer.params["MC_PITCHRATE_K"], 1.25f);
  EXPECT_FLOAT_EQ(b.peer.params["MC_YAWRATE_K"], 1.0f);
}

TEST(Px4Link, TelemetryIsConvertedToEnuFlu) {
  LinkConfig c;
  c.esc_order = {1, 0, 3, 2};
  Px4Link link(c);
  Peer peer;
  Fields imu;
  imu.numbers = {{"time_usec", {2.5e6}}, {"xacc", {0.1}},   {"yacc", {0.2}},  {"zacc", {-9.8}},
                 {"xgyro", {0.01}},      {"ygyro", {0.02}}, {"zgyro", {0.03}}};
  link.receive(peer.send("HIGHRES_IMU", imu), 0.0);
  const Eigen::Quaterniond q_enu = yawPitchRoll(0.4, 0.1, -0.2);
  const Eigen::Quaterniond q_ned = enuFluToNedFrd(q_enu);
  Fields att;
  att.numbers = {{"time_boot_ms", {2500}}, {"q1", {q_ned.w()}},   {"q2", {q_ned.x()}},
                 {"q3", {q_ned.y()}},      {"q4", {q_ned.z()}},   {"rollspeed", {0.5}},
                 {"pitchspeed", {0.25}},   {"yawspeed", {-0.125}}};
  link.receive(peer.send("ATTITUDE_QUATERNION", att), 0.0);
  Fields odom;
  odom.numbers = {{"time_usec", {3e6}},
                  {"frame_id", {1}},
                  {"child_frame_id", {12}},
                  {"x", {1.0}},
                  {"y", {2.0}},
                  {"z", {-3.0}},
                  {"q", {q_ned.w(), q_ned.x(), q_ned.y(), q_ned.z()}},
                  {"vx", {0.5}},
                  {"vy", {-0.5}},
                  {"vz", {0.25}}};
  link.receive(peer.send("ODOMETRY", odom), 0.0);
  odom.numbers["child_frame_id"] = {1};  // velocity in the local NED frame
  link.receive(peer.send("ODOMETRY", odom), 0.0);
  Fields esc;
  esc.numbers = {{"time_usec", {3e6}}, {"index", {0}}, {"rpm", {6000, 6100, 6200, 6300}}};
  link.receive(peer.send("ESC_STATUS", esc), 0.0);
  esc.numbers["index"] = {4};  // ESCs 4-7: not ours
  link.receive(peer.send("ESC_STATUS", esc), 0.0);
  Fields bad = imu;
  bad.numbers["xacc"] = {NAN};
  link.receive(peer.send("HIGHRES_IMU", bad), 0.0);

  const auto i = link.takeImu();
  ASSERT_EQ(i.size(), 1u) << "the NaN sample is dropped";
  EXPECT_DOUBLE_EQ(i[0].t_s, 2.5);
  EXPECT_TRUE(i[0].accel_flu.isApprox(Eigen::Vector3d(0.1, -0.2, 9.8), 1e-6));
  EXPECT_TRUE(i[0].gyro_flu.isApprox(Eigen::Vector3d(0.01, -0.02, -0.03), 1e-6));
  const auto a = link.takeAttitude();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_LT(angle(a[0].q_enu_flu, q_enu), 1e-6);
  EXPECT_TRUE(a[0].rates_flu.isApprox(Eigen::Vector3d(0.5, -0.25, 0.125), 1e-6));
  const auto o = link.takeOdometry();
  ASSERT_EQ(o.size(), 2u);
  EXPECT_TRUE(o[0].p_enu.isApprox(Eigen::Vector3d(2.0, 1.0, 3.0), 1e-6));
  EXPECT_TRUE(o[0].v_flu.isApprox(Eigen::Vector3d(0.5, 0.5, -0.25), 1e-6));
  // The same world velocity given in NED, expressed in the body.
  const Eigen::Vector3d v_world_enu = enuToNed(Eigen::Vector3d(0.5, -0.5, 0.25));
  EXPECT_TRUE(o[1].v_flu.isApprox(o[1].q_enu_flu.inverse() * v_world_enu, 1e-6));
  const auto e = link.takeEsc();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].speed_rad_s[0], 6100 * 2 * M_PI / 60, 1e-9);
  EXPECT_NEAR(e[0].speed_rad_s[1], 6000 * 2 * M_PI / 60, 1e-9);
  EXPECT_NEAR(e[0].speed_rad_s[2], 6300 * 2 * M_PI / 60, 1e-9);
}

TEST(Px4Link, SetpointAndMocapFramesCarryPx4Frames) {
  LinkConfig c;
  c.max_thrust_n = 40.0;
  Px4Link link(c);
  mavlink::FrameParser parser;
  const Eigen::Quaterniond q = yawPitchRoll(0.3, 0.05, -0.1);
  auto frames = parser.feed(link.attitudeTarget(q, 18.0, 2.345, 1.0));
  ASSERT_EQ(frames.size(), 1u);
  Fields f = mavlink::decodePayload(*mavlink::find("SET_ATTITUDE_TARGET"), frames[0].payload);
  const auto& qn = f.numbers["q"];
  EXPECT_LT(angle(Eigen::Quaterniond(qn[0], qn[1], qn[2], qn[3]), enuFluToNedFrd(q)), 1e-6);
  EXPECT_NEAR(f.numbers["thrust"][0], 18.0 / 40.0, 1e-6);
  EXPECT_NEAR(f.numbers["thrust_body"][2], -18.0 / 40.0, 1e-6);
  EXPECT_EQ(f.numbers["type_mask"][0], 7);
  EXPECT_EQ(f.numbers["time_boot_ms"][0], 2345);  // the setpoint's stamp
  EXPECT_TRUE(link.attitudeTarget(q, NAN, 2.345, 1.0).empty());
  EXPECT_NEAR(
      mavlink::decodePayload(*mavlink::find("SET_ATTITUDE_TARGET"),
                             parser.feed(link.attitudeTarget(q, 90.0, 2.345, 1.0))[0].payload)
          .numbers["thrust"][0],
      1.0, 1e-9);

  Odometry m;
  m.t_s = 12.5;
  m.p_enu = {1.0, 2.0, 0.5};
  m.q_enu_flu = q;
  m.v_flu = {0.2, 0.1, -0.1};
  m.w_flu = {0.0, 0.1, 0.2};
  frames = parser.feed(link.mocapOdometry(m, 1.0));
  ASSERT_EQ(frames.size(), 1u);
  f = mavlink::decodePayload(*mavlink::find("ODOMETRY"), frames[0].payload);
  EXPECT_EQ(f.numbers["frame_id"][0], kMavFrameLocalFrd);
  EXPECT_EQ(f.numbers["child_frame_id"][0], kMavFrameBodyFrd);
  EXPECT_EQ(f.numbers["estimator_type"][0], kMavEstimatorTypeMocap);
  EXPECT_NEAR(f.numbers["x"][0], 2.0, 1e-6);
  EXPECT_NEAR(f.numbers["y"][0], 1.0, 1e-6);
  EXPECT_NEAR(f.numbers["z"][0], -0.5, 1e-6);
  EXPECT_NEAR(f.numbers["vy"][0], -0.1, 1e-6);
  EXPECT_NEAR(f.numbers["yawspeed"][0], -0.2, 1e-6);
  EXPECT_TRUE(std::isnan(f.numbers["pose_covariance"][0]));
  m.p_enu.x() = NAN;
  EXPECT_TRUE(link.mocapOdometry(m, 1.0).empty());
}

}  // namespace
}  // namespace flyaware::px4

// The transports on real file descriptors: UDP on the loopback, the serial port on a
// pseudo-terminal (termios raw 8N1 as on a flight controller's TELEM port).
namespace flyaware::mavlink {
namespace {

// Reads until `n` bytes have come or `tries` reads found nothing new (each read is non-blocking).
std::vector<std::uint8_t> readSome(Transport& t, std::size_t n) {
  std::vector<std::uint8_t> got;
  for (int i = 0; i < 2000 && got.size() < n; ++i) {
    auto r = t.read();
    EXPECT_TRUE(r.ok()) << r.error().message;
    got.insert(got.end(), r.value().begin(), r.value().end());
    if (got.size() < n)
      usleep(1000);  // polling interval of the non-blocking read
  }
  return got;
}

TEST(Transport, UdpAnswersTheLastSenderWhenNoRemoteIsGiven) {
  auto a = openTransport("udp://127.0.0.1:0@");  // port 0: refused, a port is needed
  auto b = openTransport("udp://127.0.0.1:24561@");
  ASSERT_TRUE(b.ok()) << b.error().message;
  auto c = openTransport("udp://127.0.0.1:24562@127.0.0.1:24561");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_FALSE(a.ok());
  EXPECT_FALSE(b.value()->write({1}).ok()) << "nobody to answer yet";
  ASSERT_TRUE(c.value()->write({1, 2, 3}).value());
  EXPECT_EQ(readSome(*b.value(), 3), (std::vector<std::uint8_t>{1, 2, 3}));
  ASSERT_TRUE(b.value()->write({9, 8}).value());
  EXPECT_EQ(readSome(*c.value(), 2), (std::vector<std::uint8_t>{9, 8}));
}

TEST(Transport, SerialPortIsRaw8N1AtTheGivenBaud) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string slave = ptsname(master);
  auto t = openTransport("serial://" + slave + ":921600");
  ASSERT_TRUE(t.ok()) << t.error().message;
  // Bytes a cooked terminal would translate (CR, ^C, ^D, XON) pass untouched.
  const std::vector<std::uint8_t> bytes{0xFD, 0x0D, 0x03, 0x04, 0x11, 0x00, 0xFF};
  ASSERT_EQ(write(master, bytes.data(), bytes.size()), ssize_t(bytes.size()));
  EXPECT_EQ(readSome(*t.value(), bytes.size()), bytes);
  ASSERT_TRUE(t.value()->write(bytes).value());
  std::vector<std::uint8_t> back(bytes.size());
  std::size_t got = 0;
  for (int i = 0; i < 2000 && got < back.size(); ++i) {
    const ssize_t n = read(master, back.data() + got, back.size() - got);
    if (n > 0)
      got += n;
  }
  EXPECT_EQ(back, bytes);
  close(master);
  EXPECT_FALSE(openTransport("serial://" + slave + ":12345").ok()) << "not a baud rate";
  EXPECT_FALSE(openTransport("serial:///dev/null:921600").ok()) << "not a terminal";
  EXPECT_FALSE(openTransport("tcp://127.0.0.1:5760").ok());
}

}  // namespace
}  // namespace flyaware::mavlink

// Px4Link and Px4Vehicle (the simulator's stand-in for PX4) on the two ends of one link.

namespace flyaware::px4 {
namespace {

struct Pair {
  LinkConfig lc;
  VehicleConfig vc;
  std::unique_ptr<Px4Link> link;
  std::unique_ptr<Px4Vehicle> vehicle;
  double t = 0.0;

  void start() {
    link = std::make_unique<Px4Link>(lc);
    vehicle = std::make_unique<Px4Vehicle>(vc);
  }
  void run(double seconds) {
    for (const double end = t + seconds; t < end; t += 0.01) {
      vehicle->receive(link->poll(t), t);
      link->receive(vehicle->poll(t), t);
      link->receive(vehicle->imu(t, {0, 0, 9.81}, {0, 0, 0}), t);
      link->markSetpoint(t);
      link->markMocap(t);
    }
  }
};

TEST(Px4Vehicle, TakesTheLinksGainsSetpointsAndCommands) {
  Pair p;
  p.lc.max_thrust_n = 45.0;
  p.vc.max_thrust_n = 45.0;
  p.start();
  p.run(1.5);
  ASSERT_TRUE(p.link->status().gains_known);
  p.link->setRateGains({2.5, 2.75, 1.5}, p.t);
  p.run(0.5);
  EXPECT_TRUE(p.vehicle->rateGains().isApprox(Eigen::Vector3d(2.5, 2.75, 1.5), 1e-6));
  EXPECT_EQ(p.vehicle->paramWrites(), 3u);
  EXPECT_FALSE(p.vehicle->armed());
  ASSERT_TRUE(p.link->requestOffboard(p.t));
  p.run(1.5);
  EXPECT_TRUE(p.vehicle->armed());
  EXPECT_TRUE(p.vehicle->offboard());
  EXPECT_TRUE(p.link->status().armed && p.link->status().offboard);

  const Eigen::Quaterniond q = yawPitchRoll(-0.8, 0.1, 0.05);
  p.vehicle->receive(p.link->attitudeTarget(q, 20.0, 3.25, p.t), p.t);
  const VehicleSetpoint& sp = p.vehicle->setpoint();
  ASSERT_TRUE(sp.valid);
  EXPECT_DOUBLE_EQ(sp.t_s, 3.25);
  EXPECT_LT(angle(sp.q_enu_flu, q), 1e-6);
  EXPECT_NEAR(sp.thrust_n, 20.0, 1e-5);

  Odometry m;
  m.t_s = 3.25;
  m.p_enu = {1.0, -2.0, 0.75};
  m.q_enu_flu = q;
  m.v_flu = {0.1, 0.2, 0.3};
  m.w_flu = {0.01, 0.02, 0.03};
  p.vehicle->receive(p.link->mocapOdometry(m, p.t), p.t);
  ASSERT_TRUE(p.vehicle->haveMocap());
  EXPECT_DOUBLE_EQ(p.vehicle->mocap().t_s, 3.25);
  EXPECT_TRUE(p.vehicle->mocap().p_enu.isApprox(m.p_enu, 1e-6));
  EXPECT_TRUE(p.vehicle->mocap().v_flu.isApprox(m.v_flu, 1e-6));
  EXPECT_LT(angle(p.vehicle->mocap().q_enu_flu, q), 1e-6);

  // Telemetry back: PX4's estimate and the rotor speeds.
  (void)p.link->takeOdometry();
  p.link->receive(p.vehicle->odometry(m), p.t);
  p.link->receive(p.vehicle->esc(3.25, {1000.0, 1100.0, 1200.0, 1300.0}), p.t);
  const auto o = p.link->takeOdometry();
  ASSERT_EQ(o.size(), 1u);
  EXPECT_TRUE(o[0].p_enu.isApprox(m.p_enu, 1e-6));
  EXPECT_TRUE(o[0].v_flu.isApprox(m.v_flu, 1e-6));
  const auto e = p.link->takeEsc();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].speed_rad_s[3], 1300.0, 2 * M_PI / 60);  // rpm resolution
}

TEST(Px4Vehicle, TakesBodyRatesWithTheAttitudeIgnored) {
  Pair p;
  p.lc.max_thrust_n = 45.0;
  p.vc.max_thrust_n = 45.0;
  p.start();
  p.vehicle->receive(p.link->rateTarget({0.1, -0.2, 0.3}, 15.0, 4.5, 0.0), 0.0);
  const VehicleSetpoint& sp = p.vehicle->setpoint();
  ASSERT_TRUE(sp.valid);
  EXPECT_TRUE(sp.rates);
  EXPECT_DOUBLE_EQ(sp.t_s, 4.5);
  EXPECT_TRUE(sp.rates_flu.isApprox(Eigen::Vector3d(0.1, -0.2, 0.3), 1e-6));
  EXPECT_NEAR(sp.thrust_n, 15.0, 1e-5);
  mavlink::FrameParser parser;
  const auto f = mavlink::decodePayload(
      *mavlink::find("SET_ATTITUDE_TARGET"),
      parser.feed(p.link->rateTarget({0.1, -0.2, 0.3}, 15.0, 4.5, 0.0))[0].payload);
  EXPECT_EQ(f.numbers.at("type_mask")[0], kTypeMaskAttitudeIgnore);
  EXPECT_NEAR(f.numbers.at("body_pitch_rate")[0], 0.2, 1e-6);  // FRD
  EXPECT_NEAR(f.numbers.at("body_yaw_rate")[0], -0.3, 1e-6);
  EXPECT_TRUE(p.link->rateTarget({NAN, 0, 0}, 15.0, 4.5, 0.0).empty());
}

TEST(Px4Vehicle, OutOfRangeWriteIsRefusedAndTheLinkGivesUp) {
  Pair p;
  p.vc.param_max = 2.0;  // a firmware whose MC_ROLLRATE_K stops at 2
  p.start();
  p.run(1.5);
  p.link->setRateGains({3.0, 1.5, 1.2}, p.t);
  p.run(2.0);
  EXPECT_DOUBLE_EQ(p.vehicle->rateGains().x(), 1.0);
  EXPECT_NEAR(p.vehicle->rateGains().y(), 1.5, 1e-6);
  EXPECT_EQ(p.link->status().param_failures, 1u);
  EXPECT_DOUBLE_EQ(p.link->status().kk_written.x(), 1.0);
}

}  // namespace
}  // namespace flyaware::px4

// The body-rate mode's attitude loop: the attitude of the target's stamp, the feed-forward.

namespace flyaware::px4 {
namespace {

TEST(OffboardRates, UsesTheAttitudeOfTheTargetsStamp) {
  OffboardRates r{AttitudeControlParams{}};
  const Eigen::Vector3d ff(0.1, -0.2, 0.3);
  EXPECT_FALSE(r.rates(1.0, Eigen::Quaterniond::Identity(), ff)) << "no attitude yet";
  r.addAttitude(1.00, Eigen::Quaterniond::Identity());
  r.addAttitude(1.01, yawPitchRoll(0.0, 0.0, 0.2));
  // At its own attitude a target gives the feed-forward alone.
  auto sp = r.rates(1.00, Eigen::Quaterniond::Identity(), ff);
  ASSERT_TRUE(sp);
  EXPECT_DOUBLE_EQ(sp->attitude_t_s, 1.00);
  EXPECT_TRUE(sp->rates_flu.isApprox(ff, 1e-12));
  // The next target: rolled 0.2 rad, its level target rolls back (negative roll rate).
  sp = r.rates(1.01, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
  ASSERT_TRUE(sp);
  EXPECT_DOUBLE_EQ(sp->attitude_t_s, 1.01);
  EXPECT_LT(sp->rates_flu.x(), 0.0);
  // A target after the latest attitude uses the latest.
  EXPECT_DOUBLE_EQ(r.rates(1.015, Eigen::Quaterniond::Identity(), ff)->attitude_t_s, 1.01);
}

}  // namespace
}  // namespace flyaware::px4
