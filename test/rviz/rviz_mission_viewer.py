#!/usr/bin/python3
"""rviz_mission_viewer.py CONFIG OUTDIR: rviz (librviz's VisualizationFrame, the window the rviz
binary opens, through its Python bindings) on CONFIG during a grasp mission, for
test_rviz_mission.py.

It waits for the mission's phases on /mission/status, and after pre-sensing (the first
`approach`) and while carrying (`transport`, 0.5 s of sim time in) it captures:
- a screenshot of the whole window (OUTDIR/NAME.png);
- per display, its status as rviz shows it in the Displays panel (the level and each entry);
- for the displays under test, the pixels of the 3D view that differ from the background with
  only that display enabled (OUTDIR/NAME-DISPLAY.png), and for the camera image display the
  number of colours in its panel.
OUTDIR/result.json gets it all. Every wait is a condition with a deadline (wall time)."""
import json
import os
import subprocess
import sys
import time

import rospy
from python_qt_binding.QtCore import QPoint, QRect
from python_qt_binding.QtGui import QImage
from python_qt_binding.QtWidgets import QApplication, QDockWidget
from rviz import bindings as rviz

from flyaware.msg import MissionStatus

# The displays checked alone in the 3D view after pre-sensing and while carrying (the box stays
# where the object was seen, which the view, following the vehicle, leaves behind).
AFTER_PRESENSING = ("Estimated box, label", "System CoM", "Scene", "K_k", "Mission phase")
CARRYING = ("System CoM", "Scene")
CAMERA = "Camera"
BACKGROUND = (48, 48, 48)  # the config's Background Color
DRAWN_PIXELS = 250  # a display alone draws more than this many pixels over the empty view


class Viewer:
    def __init__(self, config, outdir):
        self.outdir = outdir
        self.app = QApplication(sys.argv[:1])
        self.frame = rviz.VisualizationFrame()
        self.frame.setSplashPath("")
        self.frame.initialize()
        reader = rviz.YamlConfigReader()
        cfg = rviz.Config()
        reader.readFile(cfg, config)
        self.frame.load(cfg)
        self.frame.resize(1280, 800)
        self.frame.show()
        self.manager = self.frame.getManager()
        self.phase, self.phase_time, self.reason = "", 0.0, ""
        rospy.Subscriber("/mission/status", MissionStatus, self.on_status, queue_size=20)

    def on_status(self, m):
        self.phase, self.phase_time, self.reason = m.phase, m.phase_time_s, m.reason

    def pump(self, cond, timeout_s):
        """Runs Qt's event loop until cond() holds or the deadline passes; cond()'s last value."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self.app.processEvents()
            if cond():
                return True
            time.sleep(0.01)  # polling interval of the condition wait
        return cond()

    def rendered(self, frames=6, timeout_s=60):
        """rviz has rendered `frames` more frames (a display switched on or off has been drawn)."""
        start = self.manager.getFrameCount()
        return self.pump(lambda: self.manager.getFrameCount() >= start + frames, timeout_s)

    def displays(self):
        root = self.manager.getRootDisplayGroup()
        return [root.getDisplayAt(i) for i in range(root.numDisplays())]

    @staticmethod
    def status_of(display):
        """The display's status as the Displays panel shows it: its level word and its entries."""
        for i in range(display.numChildren()):
            child = display.childAt(i)
            name = child.getName()
            if name.startswith("Status"):
                entries = {child.childAt(k).getName(): str(child.childAt(k).getValue())
                           for k in range(child.numChildren())}
                return name.split(":", 1)[-1].strip(), entries
        return "", {}

    def screen(self, path):
        """The X screen as it shows now (Ogre draws through GL, which Qt's grab() does not see)."""
        self.app.processEvents()
        subprocess.run(["import", "-display", os.environ["DISPLAY"], "-window", "root", path],
                       check=True, timeout=60)
        return QImage(path)

    @staticmethod
    def region(widget):
        top_left = widget.mapToGlobal(QPoint(0, 0))
        return QRect(top_left.x(), top_left.y(), widget.width(), widget.height())

    def view_pixels(self, path):
        """Pixels of the 3D view that are not the background colour."""
        image = self.screen(path).copy(self.region(self.frame.centralWidget()))
        image.save(path)
        bg = BACKGROUND
        changed = 0
        for y in range(0, image.height(), 2):
            for x in range(0, image.width(), 2):
                c = image.pixelColor(x, y)
                if abs(c.red() - bg[0]) + abs(c.green() - bg[1]) + abs(c.blue() - bg[2]) > 30:
                    changed += 1
        return changed * 4  # sampled every other pixel in x and y

    def camera_colours(self, path):
        """The number of colours in the camera image display's panel (0: no such panel)."""
        for dock in self.frame.findChildren(QDockWidget):
            if dock.windowTitle() == CAMERA and dock.isVisible():
                image = self.screen(path).copy(self.region(dock.widget()))
                image.save(path)
                colours = set()
                for y in range(0, image.height(), 3):
                    for x in range(0, image.width(), 3):
                        colours.add(image.pixel(x, y))
                return len(colours)
        return 0

    def capture(self, name, subjects):
        self.rendered()
        self.screen(os.path.join(self.outdir, name + ".png"))
        out = {"phase": self.phase, "sim_time_s": rospy.get_time(), "displays": {}}
        for d in self.displays():
            level, entries = self.status_of(d)
            out["displays"][d.getName()] = {"enabled": d.isEnabled(), "status": level, "entries": entries}
        out["camera_colours"] = self.camera_colours(os.path.join(self.outdir, name + "-camera.png"))
        # Each display under test alone in the 3D view, the others off (the camera panel stays).
        everything = self.displays()
        for d in everything:
            d.setEnabled(False)
        self.rendered()
        out["background_pixels"] = self.view_pixels(os.path.join(self.outdir, name + "-none.png"))
        out["drawn_pixels"] = DRAWN_PIXELS
        for d in everything:
            if d.getName() not in subjects:
                continue
            d.setEnabled(True)
            # Drawn once it has (re)subscribed and its data has come: up to a deadline.
            path = os.path.join(self.outdir, "%s-%s.png" % (name, d.getName().split(",")[0].replace(" ", "_")))
            seen = [0]

            def drawn():
                self.rendered(frames=2)
                seen[0] = self.view_pixels(path)
                return seen[0] > out["background_pixels"] + DRAWN_PIXELS
            self.pump(drawn, 40)
            out["displays"][d.getName()]["alone_pixels"] = seen[0]
            d.setEnabled(False)
        for d in everything:
            d.setEnabled(True)
        self.rendered()
        return out

    def run(self):
        result = {"captures": {}}
        presensed = self.pump(lambda: self.phase in ("approach", "descend", "grasp"), 600)
        result["phase_seen"] = self.phase
        if presensed:
            result["captures"]["presensed"] = self.capture("presensed", AFTER_PRESENSING)
            carrying = self.pump(lambda: self.phase == "transport" and self.phase_time >= 0.5
                                 or self.phase in ("place", "release", "retreat", "abort", "done"), 600)
            result["phase_at_carrying"] = self.phase
            if carrying and self.phase == "transport":
                result["captures"]["carrying"] = self.capture("carrying", CARRYING)
        result["last_phase"], result["reason"] = self.phase, self.reason
        with open(os.path.join(self.outdir, "result.json"), "w") as f:
            json.dump(result, f, indent=1)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: rviz_mission_viewer.py CONFIG OUTDIR")
    rospy.init_node("rviz_mission_viewer", disable_signals=True)
    Viewer(sys.argv[1], sys.argv[2]).run()
    os._exit(0)  # librviz's teardown after rospy's can hang; the result is written


if __name__ == "__main__":
    main()
