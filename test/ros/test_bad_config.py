"""A node given a bad required or out-of-range parameter stops at start-up with a message naming
the key and exit status 1 (it neither keeps running nor exits 0). Each node runs against a
private ROS master on a free port."""
import os
import socket
import subprocess
import time
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.path.join(os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(ROOT, "build")), "devel", "lib", "flyaware")
PLATFORM = os.path.join(ROOT, "config", "platform.yaml")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class BadConfigTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        port = free_port()
        cls.env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, PATH="/usr/sbin:/usr/bin:/sbin:/bin")
        cls.master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=cls.env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    return
            time.sleep(0.05)
        raise AssertionError("rosmaster did not come up")

    @classmethod
    def tearDownClass(cls):
        cls.master.terminate()
        cls.master.wait(timeout=10)

    def refuses(self, node, *params, key):
        p = subprocess.run([os.path.join(BIN, node), *params], env=self.env, capture_output=True,
                           text=True, timeout=60)
        out = p.stdout + p.stderr
        self.assertEqual(p.returncode, 1, "%s %s: exit %d: %s" % (node, params, p.returncode, out[-800:]))
        self.assertIn(key, out)
        return out

    def test_a_missing_platform_file_is_named(self):
        for node in ("inertia_aggregator", "mission", "rate_controller", "flight_controller", "delta_arm"):
            self.refuses(node, "__name:=" + node + "_a", "_prompt:=the red can", key="platform_file")

    def test_out_of_range_estimator_parameters_are_named(self):
        self.refuses("inertia_aggregator", "__name:=agg_b", "_platform_file:=" + PLATFORM,
                     "_no_prior_depth_m:=2.0", key="no_prior_depth_m")
        self.refuses("inertia_aggregator", "__name:=agg_c", "_platform_file:=" + PLATFORM,
                     "_release_threshold_n:=0.9", key="release_threshold_n")

    def test_bad_mission_parameters_are_named(self):
        self.refuses("mission", "__name:=mission_b", "_platform_file:=" + PLATFORM, key="prompt")
        self.refuses("mission", "__name:=mission_c", "_platform_file:=" + PLATFORM, "_prompt:=the can",
                     "_cruise_speed_m_s:=-1.0", key="cruise_speed_m_s")

    def test_an_unknown_iags_form_is_named(self):
        out = self.refuses("rate_controller", "__name:=rate_c", "_platform_file:=" + PLATFORM,
                           "_iags_form:=px4", key="iags_form")
        self.assertIn("paper or px4_param", out)

    def test_a_malformed_platform_file_is_named(self):
        bad = os.path.join(os.environ.get("TMPDIR", "/tmp"), "flyaware_bad_platform.yaml")
        with open(bad, "w") as f:
            f.write("mass_kg: -1\ninertia_kg_m2: [0.01, 0.01, 0.01]\np_MB_m: [0, 0, 0.06]\n")
        self.refuses("rate_controller", "__name:=rate_b", "_platform_file:=" + bad, key="mass_kg")

    def test_bad_files_and_urls_are_named(self):
        # Parameters that name files or URLs are checked at start-up.
        self.refuses("physical_prior_server", "__name:=prior_a", "_knowledge_base_file:=/nonexistent/kb.yaml",
                     key="knowledge_base_file")
        self.refuses("physical_prior_server", "__name:=prior_b", "_backend:=vlm", "_base_url:=ftp://example.com",
                     "_api_key_env:=HOME", key="base_url")
        self.refuses("physical_prior_server", "__name:=prior_c", "_backend:=vlm",
                     "_api_key_env:=FLYAWARE_NO_SUCH_KEY_VARIABLE", key="FLYAWARE_NO_SUCH_KEY_VARIABLE")
        self.refuses("physical_prior_server", "__name:=prior_d", "_backend:=vlm", "_api_key_env:=HOME",
                     "_prompt_template_file:=/nonexistent/prompt.txt", key="prompt_template_file")
        self.refuses("presensing", "__name:=presensing_a", "_mask_server_url:=file:///etc/passwd",
                     key="mask_server_url")
        self.refuses("presensing", "__name:=presensing_b", "_config_file:=/nonexistent/presensing.yaml",
                     key="config_file")
        self.refuses("rate_controller", "__name:=rate_c", "_platform_file:=" + PLATFORM,
                     "_control_file:=/nonexistent/control.yaml", key="control_file")

    def test_bad_fault_and_failsafe_parameters_are_named(self):
        out = self.refuses("mujoco_sim", "__name:=sim_a", "_platform_file:=" + PLATFORM,
                           "_faults:=imu_dropout@1:0.2,warp_drive@3", key="faults")
        self.assertIn("warp_drive", out)
        self.refuses("rate_controller", "__name:=rate_d", "_platform_file:=" + PLATFORM,
                     "_failsafe/odom_lost_s:=5.0", key="failsafe")
        self.refuses("presensing", "__name:=presensing_c", "_prior_timeout_s:=-1", key="prior_timeout_s")
        self.refuses("mission", "__name:=mission_d", "_platform_file:=" + PLATFORM, "_prompt:=the can",
                     "_odometry_lost_abort_s:=0.01", key="odometry_lost_abort_s")

    def test_bad_px4_bridge_parameters_are_named(self):
        self.refuses("px4_bridge", "__name:=px4_a", "_platform_file:=" + PLATFORM, "_sysid:=0", key="sysid")
        # A list parameter from the master (a command-line private parameter is a scalar).
        subprocess.run(["rosparam", "set", "/px4_b/esc_order", "[0, 0, 1, 2]"], env=self.env, check=True,
                       timeout=60)
        self.refuses("px4_bridge", "__name:=px4_b", "_platform_file:=" + PLATFORM, key="esc_order")
        self.refuses("px4_bridge", "__name:=px4_c", "_platform_file:=" + PLATFORM, "_setpoint_mode:=thrust",
                     key="setpoint_mode")
        self.refuses("px4_bridge", "__name:=px4_d", "_platform_file:=" + PLATFORM, "_rate_hz:=-5",
                     key="rate_hz")
        self.refuses("px4_bridge", "__name:=px4_e", "_platform_file:=" + PLATFORM, "_url:=carrier-pigeon://a",
                     key="url")


if __name__ == "__main__":
    unittest.main()
