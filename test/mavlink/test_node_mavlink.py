"""The MAVLink 2 codec against an independent implementation, node-mavlink (npm, installed by
make setup into test/mavlink/node_modules): every message the bridge sends, encoded by
flyaware_mavlink, must be accepted by node-mavlink's CRC check and decode to the same field
values; PX4-like telemetry encoded by node-mavlink must decode in flyaware_mavlink to the same
values; a corrupted frame and stray bytes between them are counted and skipped, the frames around
them kept. node-mavlink 2.3.0 (mavlink-mappings 1.0) has no ESC_STATUS: that message is checked
by test_mavlink only (its published CRC_EXTRA and length)."""
import json
import os
import struct
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
HERE = os.path.join(ROOT, "test", "mavlink")
TOOL = os.path.join(os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(ROOT, "build")), "devel", "lib", "flyaware",
                    "flyaware_mavlink")


def f32(v):
    return struct.unpack("f", struct.pack("f", v))[0]


# What the bridge sends to PX4 and what PX4 sends back, each with every field set.
SENT = [
    {"msg": "HEARTBEAT", "seq": 1, "sysid": 255, "compid": 190,
     "fields": {"type": 18, "autopilot": 8, "base_mode": 0, "custom_mode": 0, "system_status": 4, "mavlink_version": 3}},
    {"msg": "SET_ATTITUDE_TARGET", "seq": 2, "sysid": 255, "compid": 190,
     "fields": {"time_boot_ms": 123456, "target_system": 1, "target_component": 1, "type_mask": 7,
                "q": [0.9238795, 0.0, 0.0, 0.3826834], "body_roll_rate": 0.125, "body_pitch_rate": -0.25,
                "body_yaw_rate": 0.5, "thrust": 0.62, "thrust_body": [0.0, 0.0, -0.62]}},
    {"msg": "PARAM_SET", "seq": 3, "sysid": 255, "compid": 190,
     "fields": {"target_system": 1, "target_component": 1, "param_id": "MC_ROLLRATE_K", "param_value": 2.6,
                "param_type": 9}},
    {"msg": "PARAM_REQUEST_READ", "seq": 4, "sysid": 255, "compid": 190,
     "fields": {"target_system": 1, "target_component": 1, "param_id": "MC_YAWRATE_K", "param_index": -1}},
    {"msg": "COMMAND_LONG", "seq": 5, "sysid": 255, "compid": 190,
     "fields": {"target_system": 1, "target_component": 1, "command": 400, "confirmation": 0, "param1": 1.0,
                "param2": 0.0, "param3": 0.0, "param4": 0.0, "param5": 0.0, "param6": 0.0, "param7": 0.0}},
    {"msg": "ODOMETRY", "seq": 6, "sysid": 255, "compid": 190,
     "fields": {"time_usec": 1234567890123, "frame_id": 20, "child_frame_id": 12, "x": 1.5, "y": -0.25, "z": -1.2,
                "q": [1.0, 0.0, 0.0, 0.0], "vx": 0.1, "vy": 0.2, "vz": -0.3, "rollspeed": 0.01, "pitchspeed": 0.02,
                "yawspeed": 0.03, "pose_covariance": [float("nan")] + [0.0] * 20,
                "velocity_covariance": [float("nan")] + [0.0] * 20, "reset_counter": 2, "estimator_type": 6,
                "quality": 100}},
]
RECEIVED = [
    {"msg": "HEARTBEAT", "seq": 10, "sysid": 1, "compid": 1,
     "fields": {"type": 2, "autopilot": 12, "base_mode": 157, "custom_mode": 393216, "system_status": 4,
                "mavlink_version": 3}},
    {"msg": "HIGHRES_IMU", "seq": 11, "sysid": 1, "compid": 1,
     "fields": {"time_usec": 987654321, "xacc": 0.12, "yacc": -0.05, "zacc": -9.79, "xgyro": 0.011, "ygyro": -0.02,
                "zgyro": 0.003, "xmag": 0.2, "ymag": 0.0, "zmag": 0.4, "abs_pressure": 1013.2, "diff_pressure": 0.0,
                "pressure_alt": 12.5, "temperature": 31.0, "fields_updated": 4095, "id": 0}},
    {"msg": "ATTITUDE_QUATERNION", "seq": 12, "sysid": 1, "compid": 1,
     "fields": {"time_boot_ms": 5000, "q1": 0.99, "q2": 0.01, "q3": -0.02, "q4": 0.14, "rollspeed": 0.1,
                "pitchspeed": -0.1, "yawspeed": 0.05, "repr_offset_q": [0.0, 0.0, 0.0, 0.0]}},
    {"msg": "ODOMETRY", "seq": 13, "sysid": 1, "compid": 1,
     "fields": {"time_usec": 5000000, "frame_id": 1, "child_frame_id": 12, "x": 3.0, "y": 0.5, "z": -1.6,
                "q": [0.7071068, 0.0, 0.0, 0.7071068], "vx": 1.0, "vy": 0.0, "vz": 0.1, "rollspeed": 0.0,
                "pitchspeed": 0.0, "yawspeed": 0.2, "pose_covariance": [0.01] * 21, "velocity_covariance": [0.02] * 21,
                "reset_counter": 0, "estimator_type": 1, "quality": 90}},
    {"msg": "PARAM_VALUE", "seq": 15, "sysid": 1, "compid": 1,
     "fields": {"param_id": "MC_PITCHRATE_K", "param_value": 2.4, "param_type": 9, "param_count": 1024,
                "param_index": 321}},
    {"msg": "COMMAND_ACK", "seq": 16, "sysid": 1, "compid": 1,
     "fields": {"command": 400, "result": 0, "progress": 0, "result_param2": 0, "target_system": 255,
                "target_component": 190}},
]


def run(cmd, stdin):
    p = subprocess.run(cmd, input=stdin, capture_output=True, text=True, timeout=60, cwd=HERE)
    if p.returncode != 0:
        raise AssertionError("%s failed (%d): %s" % (" ".join(cmd), p.returncode, p.stderr[-2000:]))
    return [json.loads(line) for line in p.stdout.splitlines() if line.strip()]


def nan_as_null(v):
    if isinstance(v, float) and v != v:
        return None
    if isinstance(v, list):
        return [nan_as_null(x) for x in v]
    if isinstance(v, dict):
        return {k: nan_as_null(x) for k, x in v.items()}
    return v


def jsonl(msgs):
    return "".join(json.dumps(nan_as_null(m)) + "\n" for m in msgs)


class NodeMavlinkTest(unittest.TestCase):
    def assertSameFields(self, want, got, msg):
        for name, value in want.items():
            self.assertIn(name, got, "%s.%s" % (msg, name))
            if isinstance(value, str):
                self.assertEqual(got[name], value, "%s.%s" % (msg, name))
            elif isinstance(value, list):
                self.assertEqual(len(got[name]), len(value), "%s.%s" % (msg, name))
                for a, b in zip(value, got[name]):
                    if a != a:  # NaN (an unknown covariance) must stay NaN
                        self.assertTrue(b is None or b != b, "%s.%s" % (msg, name))
                    else:
                        self.assertAlmostEqual(b, f32(a), places=6, msg="%s.%s" % (msg, name))
            else:
                self.assertAlmostEqual(got[name], f32(value) if isinstance(value, float) else value, places=6,
                                       msg="%s.%s" % (msg, name))

    def test_frames_both_ways(self):
        hex_lines = subprocess.run([TOOL, "encode"], input=jsonl(SENT), capture_output=True, text=True,
                                   check=True, timeout=60).stdout
        decoded = run(["node", "peer.mjs", "decode"], hex_lines)
        counters = decoded.pop()["counters"]
        self.assertEqual(counters, {"valid": len(SENT), "invalid": 0, "unknown": 0})
        self.assertEqual([d["msg"] for d in decoded], [m["msg"] for m in SENT])
        for want, got in zip(SENT, decoded):
            self.assertEqual((got["seq"], got["sysid"], got["compid"]), (want["seq"], want["sysid"], want["compid"]))
            self.assertSameFields(want["fields"], got["fields"], want["msg"])
        # node-mavlink's frames of PX4-like telemetry, with a corrupted copy and stray bytes between.
        theirs = subprocess.run(["node", "peer.mjs", "encode"], input=jsonl(RECEIVED), capture_output=True,
                                text=True, check=True, timeout=60, cwd=HERE).stdout.split()
        self.assertEqual(len(theirs), len(RECEIVED))
        corrupt = bytearray.fromhex(theirs[1])
        corrupt[14] ^= 0x10
        stream = theirs[0] + "00ff13" + corrupt.hex() + "".join(theirs[1:])
        ours = run([TOOL, "decode"], stream)
        counters = ours.pop()["counters"]
        self.assertEqual(counters["frames"], len(RECEIVED))
        self.assertEqual(counters["crc_errors"], 1)
        self.assertGreater(counters["skipped_bytes"], 0)
        self.assertEqual([d["msg"] for d in ours], [m["msg"] for m in RECEIVED])
        for want, got in zip(RECEIVED, ours):
            self.assertEqual(got["seq"], want["seq"])
            self.assertSameFields(want["fields"], got["fields"], want["msg"])


if __name__ == "__main__":
    unittest.main()
