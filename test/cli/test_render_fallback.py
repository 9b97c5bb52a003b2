"""The OSMesa fallback renders the same exact depth as EGL (a process-wide choice, hence a
separate process): the simulator's camera test run with FLYAWARE_GL=osmesa."""
import os
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(ROOT, "build"))


class RenderFallbackTest(unittest.TestCase):
    def test_osmesa_renders_the_camera(self):
        binary = os.path.join(BUILD, "devel", "lib", "flyaware", "test_simulator")
        env = dict(os.environ, FLYAWARE_GL="osmesa")
        p = subprocess.run([binary, "--gtest_filter=*DepthOfTheFloor*"], env=env, capture_output=True,
                           text=True, timeout=300, stdin=subprocess.DEVNULL)
        self.assertEqual(p.returncode, 0, p.stdout[-3000:] + p.stderr[-3000:])
        self.assertIn("[  PASSED  ] 1 test", p.stdout)


if __name__ == "__main__":
    unittest.main()
