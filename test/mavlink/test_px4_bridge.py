#!/usr/bin/env python3
"""The px4_bridge node against a PX4-like peer built on node-mavlink (test/mavlink/px4_peer.mjs,
an implementation independent of ours) over UDP: the link comes up and the bridge reads
MC_*RATE_K; PX4's telemetry reaches the onboard topics converted from NED/FRD to ENU/FLU; K_k
is written as MC_*RATE_K and confirmed; arming and OFFBOARD follow the operator's request; the
attitude setpoints (body rates of the bridge's attitude loop) and the motion capture go out as
SET_ATTITUDE_TARGET and ODOMETRY, every
frame passing node-mavlink's CRC check; a corrupted frame and stray bytes are counted and
skipped; a bad ~url or gain threshold stops the node naming it; a write PX4 does not confirm is retried and given up with an error; a silent link
trips the watchdog; on exit the bridge writes back the gains it found. Run by rostest
(test/mavlink/px4_bridge.test), which provides the master."""
import json
import math
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(ROOT, "build"))
# The package's messages from the build's devel space (make run_tests does not put it on the path).
sys.path.insert(0, os.path.join(BUILD, "devel", "lib", "python3", "dist-packages"))

import rospy  # noqa: E402
from flyaware.msg import AttitudeTarget, Px4Status, SystemInertia  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from sensor_msgs.msg import Imu  # noqa: E402
from std_msgs.msg import Bool  # noqa: E402

PEER = os.path.join(ROOT, "test", "mavlink", "px4_peer.mjs")
BRIDGE = os.path.join(BUILD, "devel", "lib", "flyaware", "px4_bridge")
# The setpoint the test streams: yaw 30 deg in ENU, 12 N of collective thrust.
YAW = math.radians(30.0)
THRUST_N = 12.0
FF = (0.1, -0.2, 0.3)  # the position loop's body-rate feed-forward [rad/s]
MAX_THRUST_N = 4 * 1.81712e-6 * 2500.0 ** 2  # the mixer's four rotors at full speed


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not rospy.is_shutdown():
        if condition():
            return
        time.sleep(0.02)  # polling interval of the wait
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))


class Px4BridgeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_px4_bridge")
        cls.tmp = tempfile.mkdtemp(prefix="flyaware_px4_")
        cls.log = os.path.join(cls.tmp, "peer.jsonl")
        peer_port, bridge_port = free_port(), free_port()
        cls.peer = subprocess.Popen(["node", PEER, "--port", str(peer_port), "--bridge-port", str(bridge_port),
                                     "--log", cls.log], stdin=subprocess.PIPE, text=True)
        cls.status = None
        cls.imu, cls.odom, cls.attitude = None, None, None
        rospy.Subscriber("px4/status", Px4Status, lambda m: setattr(cls, "status", m))
        rospy.Subscriber("imu/data_raw", Imu, lambda m: setattr(cls, "imu", m))
        rospy.Subscriber("px4/odom", Odometry, lambda m: setattr(cls, "odom", m))
        rospy.Subscriber("px4/attitude", Imu, lambda m: setattr(cls, "attitude", m))
        cls.att_pub = rospy.Publisher("flight/attitude_target", AttitudeTarget, queue_size=10)
        cls.mocap_pub = rospy.Publisher("mocap/odom", Odometry, queue_size=10)
        cls.inertia_pub = rospy.Publisher("system_inertia", SystemInertia, queue_size=10)
        cls.offboard_pub = rospy.Publisher("px4/offboard", Bool, queue_size=1, latch=True)
        cls.bridge = subprocess.Popen([BRIDGE, "__name:=px4_bridge",
                                       "_url:=udp://127.0.0.1:%d@127.0.0.1:%d" % (bridge_port, peer_port),
                                       "_platform_file:=%s" % os.path.join(ROOT, "config", "platform.yaml"),
                                       "_param_timeout_s:=0.2", "_link_timeout_s:=1.0"])
        cls.kk = (1.0, 1.0, 1.0)
        cls.streaming = True
        cls.streamer = threading.Thread(target=cls.stream, daemon=True)
        cls.streamer.start()

    @classmethod
    def tearDownClass(cls):
        cls.streaming = False
        for p in (cls.bridge, cls.peer):
            if p.poll() is None:
                p.kill()
                p.wait()

    @classmethod
    def stream(cls):
        """The onboard loops' outputs at 100 Hz: the attitude target, the motion capture, and
        the system inertia's K_k."""
        period = 0.01
        t_next = time.monotonic()
        while cls.streaming and not rospy.is_shutdown():
            stamp = rospy.Time.now()
            o = Odometry()
            o.header.stamp = stamp
            o.pose.pose.position.x, o.pose.pose.position.y, o.pose.pose.position.z = 1.5, -0.5, 2.0
            o.pose.pose.orientation.w, o.pose.pose.orientation.z = math.cos(YAW / 2), math.sin(YAW / 2)
            o.twist.twist.linear.x, o.twist.twist.linear.y = 0.3, 0.1
            o.twist.twist.angular.z = 0.2
            cls.mocap_pub.publish(o)
            # At the mocap's attitude, with the position loop's rate feed-forward.
            a = AttitudeTarget()
            a.header.stamp = stamp
            a.orientation.w, a.orientation.z = math.cos(YAW / 2), math.sin(YAW / 2)
            a.body_rate.x, a.body_rate.y, a.body_rate.z = FF
            a.thrust_n = THRUST_N
            cls.att_pub.publish(a)
            s = SystemInertia()
            s.header.stamp = stamp
            s.K_k_diag.x, s.K_k_diag.y, s.K_k_diag.z = cls.kk
            cls.inertia_pub.publish(s)
            t_next += period
            time.sleep(max(0.0, t_next - time.monotonic()))  # the stream's 100 Hz period

    def rows(self):
        with open(self.log) as f:
            return [json.loads(l) for l in f if l.strip()]

    def peer_command(self, line):
        """Sends the peer a command and waits until it is in force (the peer acknowledges it)."""
        acked = sum(1 for r in self.rows() if r.get("ack") == line)
        self.peer.stdin.write(line + "\n")
        self.peer.stdin.flush()
        if line != "exit":
            wait_for(lambda: sum(1 for r in self.rows() if r.get("ack") == line) > acked, 5, "the peer: " + line)

    def frames(self, name=None):
        return [r for r in self.rows() if "msg" in r and (name is None or r["msg"] == name)]

    def test_0_a_bad_url_stops_the_bridge_naming_the_parameter(self):
        p = subprocess.run([BRIDGE, "__name:=px4_bridge_bad", "_url:=tcp://127.0.0.1:5760",
                            "_platform_file:=%s" % os.path.join(ROOT, "config", "platform.yaml")],
                           capture_output=True, text=True, timeout=30)
        self.assertEqual(p.returncode, 1)
        self.assertIn("px4_bridge_bad/url", p.stdout + p.stderr)
        p = subprocess.run([BRIDGE, "__name:=px4_bridge_bad", "_url:=udp://:14999@", "_kk_threshold:=-1",
                            "_platform_file:=%s" % os.path.join(ROOT, "config", "platform.yaml")],
                           capture_output=True, text=True, timeout=30)
        self.assertEqual(p.returncode, 1)
        self.assertIn("px4_bridge_bad/kk_threshold", p.stdout + p.stderr)

    def test_1_link_comes_up_and_the_gains_are_read(self):
        wait_for(lambda: self.status is not None and self.status.link_alive and self.status.gains_known, 30,
                 "the link and MC_*RATE_K read back")
        reads = {f["fields"]["param_id"] for f in self.frames("PARAM_REQUEST_READ")}
        self.assertEqual(reads, {"MC_ROLLRATE_K", "MC_PITCHRATE_K", "MC_YAWRATE_K"})
        wait_for(lambda: self.frames("HEARTBEAT"), 5, "the bridge's HEARTBEAT")
        hb = self.frames("HEARTBEAT")[0]
        self.assertEqual((hb["sysid"], hb["compid"], hb["fields"]["type"]), (1, 191, 18))

    def test_2_telemetry_is_converted_to_enu_flu(self):
        wait_for(lambda: self.imu and self.odom and self.attitude, 10, "telemetry on the onboard topics")
        a, w = self.imu.linear_acceleration, self.imu.angular_velocity
        for got, want in (((a.x, a.y, a.z), (0.1, -0.2, 9.8)), ((w.x, w.y, w.z), (0.01, -0.02, -0.03))):
            for g, e in zip(got, want):
                self.assertAlmostEqual(g, e, places=5)
        p, q, v = self.odom.pose.pose.position, self.odom.pose.pose.orientation, self.odom.twist.twist.linear
        self.assertAlmostEqual(p.x, 2.0, places=5)
        self.assertAlmostEqual(p.y, 1.0, places=5)
        self.assertAlmostEqual(p.z, 3.0, places=5)
        # PX4 level with its nose north: ENU yaw +90 deg.
        self.assertAlmostEqual(abs(q.w), math.sqrt(0.5), places=5)
        self.assertAlmostEqual(abs(q.z), math.sqrt(0.5), places=5)
        self.assertAlmostEqual(v.x, 0.5, places=5)
        self.assertAlmostEqual(v.y, 0.5, places=5)
        self.assertAlmostEqual(v.z, -0.25, places=5)
        self.assertAlmostEqual(self.attitude.angular_velocity.x, 0.5, places=5)

    def test_3_kk_is_written_as_mc_rate_k_and_confirmed(self):
        wait_for(lambda: self.status and self.status.gains_known, 30, "MC_*RATE_K read back")
        type(self).kk = (2.5, 2.7, 1.4)
        wait_for(lambda: abs(self.status.kk_written.x - 2.5) < 1e-5 and abs(self.status.kk_written.y - 2.7) < 1e-5
                 and abs(self.status.kk_written.z - 1.4) < 1e-5, 10, "PX4 to confirm K_k")
        sets = {f["fields"]["param_id"]: f["fields"]["param_value"] for f in self.frames("PARAM_SET")}
        self.assertAlmostEqual(sets["MC_ROLLRATE_K"], 2.5, places=5)
        self.assertAlmostEqual(sets["MC_YAWRATE_K"], 1.4, places=5)
        self.assertEqual(self.status.param_failures, 0)

    def test_4_arms_and_switches_to_offboard_on_request(self):
        wait_for(lambda: self.status and self.status.link_alive, 30, "the link")
        self.assertFalse(self.status.armed)
        self.offboard_pub.publish(Bool(data=True))
        wait_for(lambda: self.status.armed and self.status.offboard, 10, "armed in OFFBOARD")
        commands = [f["fields"]["command"] for f in self.frames("COMMAND_LONG")]
        self.assertEqual(commands[:2], [176, 400])  # OFFBOARD, then arm

    def test_5_setpoints_and_mocap_go_out_in_px4_frames(self):
        wait_for(lambda: self.status and self.status.link_alive, 30, "the link")
        t_end = self.frames()[-1]["t"]
        sp = [f for f in self.frames("SET_ATTITUDE_TARGET") if t_end - 2.0 <= f["t"] <= t_end]
        self.assertGreaterEqual(len(sp) / 2.0, 90.0, "SET_ATTITUDE_TARGET rate (the onboard loop streams 100 Hz)")
        # ~setpoint_mode rates (the default): the body rates of the bridge's attitude loop, here at
        # the target attitude, so the feed-forward alone, in FRD; the attitude ignored.
        f = sp[-1]["fields"]
        self.assertEqual(f["type_mask"], 128)
        self.assertAlmostEqual(f["body_roll_rate"], FF[0], places=3)
        self.assertAlmostEqual(f["body_pitch_rate"], -FF[1], places=3)
        self.assertAlmostEqual(f["body_yaw_rate"], -FF[2], places=3)
        self.assertAlmostEqual(f["thrust"], THRUST_N / MAX_THRUST_N, places=5)
        o = self.frames("ODOMETRY")[-1]["fields"]
        self.assertEqual((o["frame_id"], o["child_frame_id"], o["estimator_type"]), (20, 12, 6))
        self.assertAlmostEqual(o["x"], -0.5, places=5)
        self.assertAlmostEqual(o["y"], 1.5, places=5)
        self.assertAlmostEqual(o["z"], -2.0, places=5)
        self.assertAlmostEqual(o["vy"], -0.1, places=5)
        self.assertAlmostEqual(o["yawspeed"], -0.2, places=5)

    def test_6_corrupted_frames_are_counted_and_skipped(self):
        wait_for(lambda: self.status and self.status.link_alive, 30, "the link")
        before = self.status.frames_in
        self.peer_command("garbage")
        wait_for(lambda: self.status.crc_errors >= 1, 5, "the CRC error counted")
        wait_for(lambda: self.status.frames_in > before + 50, 5, "frames after it")
        self.assertTrue(self.status.link_alive)

    def test_7_an_unconfirmed_write_is_retried_then_given_up(self):
        wait_for(lambda: self.status and self.status.gains_known, 30, "MC_*RATE_K read back")
        self.peer_command("refuse MC_YAWRATE_K")
        type(self).kk = (2.5, 2.7, 1.2)
        wait_for(lambda: self.status.param_failures >= 1, 10, "the write given up")
        self.assertIn("MC_YAWRATE_K", self.status.error)
        tries = [f for f in self.frames("PARAM_SET") if f["fields"]["param_id"] == "MC_YAWRATE_K"
                 and abs(f["fields"]["param_value"] - 1.2) < 1e-5]
        self.assertEqual(len(tries), 3)  # param_tries
        self.assertAlmostEqual(self.status.kk_written.z, 1.4, places=5)  # what PX4 keeps

    def test_8_a_silent_link_trips_the_watchdog(self):
        wait_for(lambda: self.status and self.status.link_alive, 30, "the link")
        losses = self.status.link_losses
        self.peer_command("silent")
        wait_for(lambda: not self.status.link_alive, 5, "the watchdog")
        self.assertEqual(self.status.link_losses, losses + 1)
        self.assertIn("link lost", self.status.error)
        self.peer_command("resume")
        wait_for(lambda: self.status.link_alive, 5, "the link back")

    def test_9_the_gains_found_are_restored_on_exit(self):
        wait_for(lambda: self.status and self.status.link_alive and self.status.gains_known, 30, "the link")
        wait_for(lambda: abs(self.status.kk_written.x - 2.5) < 1e-5, 10, "MC_ROLLRATE_K written")
        self.peer_command("accept MC_YAWRATE_K")
        self.bridge.send_signal(signal.SIGINT)
        self.assertEqual(self.bridge.wait(timeout=20), 0)
        self.peer_command("exit")
        self.peer.wait(timeout=10)
        with open(self.log) as f:
            last = json.loads(f.read().splitlines()[-1])
        self.assertEqual(last["params"], {"MC_ROLLRATE_K": 1.0, "MC_PITCHRATE_K": 1.0, "MC_YAWRATE_K": 1.0})
        # Every frame the bridge sent passed node-mavlink's CRC check.
        self.assertEqual(last["counters"]["invalid"], 0)
        self.assertGreater(last["counters"]["valid"], 500)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("flyaware", "test_px4_bridge", Px4BridgeTest)
