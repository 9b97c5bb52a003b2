"""rviz during the grasp mission (the coffee can, carried at 0.5 m/s so that rviz, drawing in
software under Xvfb, has time to be looked at): rviz_mission_viewer.py opens rviz's own window on
config/rviz/flyaware.rviz and looks at it after pre-sensing and while carrying. Asserted, from
rviz's display status and from the pixels:
- every display's status is Ok (the robot model's included), and the camera image display has
  received images and shows a picture;
- after pre-sensing, the estimated box and its label, the system CoM, the scene, the K_k text and
  the mission phase each draw pixels in the 3D view with every other display off;
- while carrying, the system CoM and the scene (the held object follows the end effector) do.
And `grasp_mission.launch rviz:=true` starts rviz on the package's config. The screenshots are
saved in build/test_results/rviz_mission (or $FLYAWARE_SCREENSHOT_DIR). Waits are conditions
with deadlines."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # (nosetests -P adds no path)
from test_rviz_screenshot import free_display, free_port, run, stop_all, wait_for  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIG = os.path.join(ROOT, "config", "rviz", "flyaware.rviz")
VIEWER = os.path.join(ROOT, "test", "rviz", "rviz_mission_viewer.py")
SHOTS = os.environ.get("FLYAWARE_SCREENSHOT_DIR", os.path.join(ROOT, "build", "test_results", "rviz_mission"))


class RvizMissionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="flyaware_rviz_mission_")
        port = free_port()
        display = ":%d" % free_display()
        cls.env = dict(os.environ, PATH="/usr/sbin:/usr/bin:/sbin:/bin", ROS_HOME=cls.tmp,
                       ROS_MASTER_URI="http://127.0.0.1:%d" % port, LIBGL_ALWAYS_SOFTWARE="1",
                       DISPLAY=display)
        cls.procs = []
        cls.procs.append(subprocess.Popen(["Xvfb", display, "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        assert wait_for(lambda: os.path.exists("/tmp/.X11-unix/X" + display[1:]), 30), "Xvfb did not start"
        cls.launch_log = open(os.path.join(cls.tmp, "launch.log"), "w")
        cls.procs.append(subprocess.Popen(
            ["roslaunch", "-p", str(port), "flyaware", "grasp_mission.launch", "object:=coffee_can", "seed:=1",
             "prompt:=the red can of coffee beans", "presense_position:=[1.97, 0.0, 1.61]",
             "land:=false", "transport_speed:=0.5", "timeout:=600"],
            env=cls.env, stdout=cls.launch_log, stderr=subprocess.STDOUT))
        assert wait_for(lambda: run(["rosparam", "get", "/use_sim_time"], env=cls.env).returncode == 0, 180), \
            "the launch did not set its parameters"
        outdir = os.path.join(cls.tmp, "viewer")
        os.makedirs(outdir)
        # The viewer imports the package's messages (flyaware.msg) from the build's devel space.
        build = os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(ROOT, "build"))
        viewer_env = dict(cls.env, PYTHONPATH=os.pathsep.join(
            [os.path.join(build, "devel", "lib", "python3", "dist-packages")] +
            [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
        viewer = subprocess.run(["/usr/bin/python3", VIEWER, CONFIG, outdir], env=viewer_env,
                                capture_output=True, text=True, timeout=1200)
        cls.viewer_log = viewer.stdout[-3000:] + viewer.stderr[-3000:]
        cls.result = None
        if os.path.exists(os.path.join(outdir, "result.json")):
            with open(os.path.join(outdir, "result.json")) as f:
                cls.result = json.load(f)
        shutil.rmtree(SHOTS, ignore_errors=True)
        shutil.copytree(outdir, SHOTS)

    @classmethod
    def tearDownClass(cls):
        stop_all(cls.procs, 30)
        cls.launch_log.close()

    def capture(self, name):
        self.assertIsNotNone(self.result, "the viewer wrote no result: " + self.viewer_log)
        self.assertIn(name, self.result["captures"], "no '%s' capture (phases: %s at carrying, last %s %s)" % (
            name, self.result.get("phase_at_carrying"), self.result["last_phase"], self.result["reason"]))
        return self.result["captures"][name]

    def assertStatusOk(self, cap):
        for name, d in cap["displays"].items():
            self.assertTrue(d["enabled"], name)
            self.assertEqual(d["status"], "Ok", "%s: %s" % (name, d["entries"]))
        camera = cap["displays"]["Camera"]["entries"]
        self.assertRegex(camera.get("Image", ""), r"^[1-9][0-9]* images received$")
        self.assertGreater(cap["camera_colours"], 10, "the camera panel shows no picture")

    def assertDrawn(self, cap, names):
        for name in names:
            drawn = cap["displays"][name].get("alone_pixels", 0) - cap["background_pixels"]
            self.assertGreater(drawn, cap["drawn_pixels"], "%s draws %d pixels alone" % (name, drawn))

    def test_after_presensing(self):
        cap = self.capture("presensed")
        self.assertStatusOk(cap)
        self.assertEqual(cap["displays"]["Robot"]["entries"].get("URDF"), "URDF parsed OK")
        self.assertDrawn(cap, ("Estimated box, label", "System CoM", "Scene", "K_k", "Mission phase"))

    def test_while_carrying(self):
        cap = self.capture("carrying")
        self.assertEqual(cap["phase"], "transport")
        self.assertStatusOk(cap)
        self.assertDrawn(cap, ("System CoM", "Scene"))

    def test_rviz_arg_starts_rviz_on_the_config(self):
        p = run(["roslaunch", "--args", "/rviz", "flyaware", "grasp_mission.launch", "rviz:=true"], env=self.env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("-d " + CONFIG, p.stdout)


if __name__ == "__main__":
    unittest.main()
