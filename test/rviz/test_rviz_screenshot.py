"""rviz with config/rviz/flyaware.rviz under Xvfb: it starts on the package's config, renders
the robot model (URDF) under a tf tree, and a screenshot is saved (build/test_results or
$FLYAWARE_SCREENSHOT). Waits are conditions with timeouts, not fixed sleeps."""
import os
import socket
import subprocess
import tempfile
import time
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIG = os.path.join(ROOT, "config", "rviz", "flyaware.rviz")
URDF = os.path.join(ROOT, "sim", "urdf", "aerial_manipulator.urdf")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def free_display():
    for n in range(90, 200):
        if not os.path.exists("/tmp/.X11-unix/X%d" % n) and not os.path.exists("/tmp/.X%d-lock" % n):
            return n
    raise RuntimeError("no free X display")


def wait_for(cond, timeout_s, poll_s=0.2):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if cond():
            return True
        time.sleep(poll_s)  # polling interval of a condition wait
    return cond()


def run(cmd, **kw):
    """A command that may be slow on a loaded machine (rosnode list took over 30 s at a load of
    14): one that times out is an attempt that failed, and the condition waiting on it tries
    again until its own deadline."""
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=30, **kw)
    except subprocess.TimeoutExpired:
        return subprocess.CompletedProcess(cmd, -1, "", "timed out after 30 s")


def stop_all(procs, wait_s):
    """Terminates the processes, the last started first; kills one that is not gone in wait_s."""
    for p in reversed(procs):
        p.terminate()
        try:
            p.wait(wait_s)
        except subprocess.TimeoutExpired:
            p.kill()


class RvizScreenshotTest(unittest.TestCase):
    def setUp(self):
        self.procs = []
        self.tmp = tempfile.mkdtemp(prefix="flyaware_rviz_")
        self.env = dict(os.environ, PATH="/usr/sbin:/usr/bin:/sbin:/bin", ROS_HOME=self.tmp,
                        ROS_MASTER_URI="http://127.0.0.1:%d" % free_port(), LIBGL_ALWAYS_SOFTWARE="1")
        self.display = ":%d" % free_display()
        self.env["DISPLAY"] = self.display

    def tearDown(self):
        stop_all(self.procs, 10)

    def start(self, *cmd, **kw):
        p = subprocess.Popen(list(cmd), env=self.env, stdout=subprocess.DEVNULL, stderr=kw.get("stderr", subprocess.DEVNULL))
        self.procs.append(p)
        return p

    def run_ros(self, *cmd):
        return run(list(cmd), env=self.env)

    def test_rviz_renders_the_config(self):
        self.start("Xvfb", self.display, "-screen", "0", "1280x800x24", "-nolisten", "tcp")
        self.assertTrue(wait_for(lambda: os.path.exists("/tmp/.X11-unix/X" + self.display[1:]), 30))
        port = self.env["ROS_MASTER_URI"].rsplit(":", 1)[1]
        self.start("roscore", "-p", port)
        self.assertTrue(wait_for(lambda: self.run_ros("rosparam", "list").returncode == 0, 120))
        self.assertEqual(self.run_ros("rosparam", "set", "-t", URDF, "/robot_description").returncode, 0)
        # A tf tree for the model: world -> base_link, the fixed joints from robot_state_publisher.
        self.start("rosrun", "tf2_ros", "static_transform_publisher", "3", "0", "1.2", "0", "0", "0",
                   "world", "base_link")
        self.start("rosrun", "robot_state_publisher", "robot_state_publisher")
        log = open(os.path.join(self.tmp, "rviz.log"), "w")
        rviz = self.start("rviz", "-d", CONFIG, stderr=log)
        self.assertTrue(wait_for(lambda: "/rviz" in self.run_ros("rosnode", "list").stdout, 180),
                        "rviz did not register with the master")
        shot = os.environ.get("FLYAWARE_SCREENSHOT",
                              os.path.join(ROOT, "build", "test_results", "rviz_screenshot.png"))
        os.makedirs(os.path.dirname(shot), exist_ok=True)

        def rendered():
            if rviz.poll() is not None:
                return True
            if run(["import", "-display", self.display, "-window", "root", shot], env=self.env).returncode != 0:
                return False
            # The main window covers the screen (the splash covers a sixth of it) with many colours.
            cover = run(["convert", shot, "-fill", "white", "+opaque", "black", "-format", "%[fx:mean]", "info:"])
            colours = run(["identify", "-format", "%k", shot])
            return (cover.returncode == 0 and float(cover.stdout.strip() or 0) > 0.6 and
                    colours.returncode == 0 and int(colours.stdout.strip() or 0) > 200)
        self.assertTrue(wait_for(rendered, 180, poll_s=1.0), "no rendered screenshot")
        self.assertIsNone(rviz.poll(), "rviz exited: see %s" % log.name)
        self.assertGreater(os.path.getsize(shot), 10000)


if __name__ == "__main__":
    unittest.main()
