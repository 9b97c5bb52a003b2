"""The VLM API key never leaves the physical_prior_server: not in its output or ROS log files,
not in a bag of everything it published, not in `rosparam dump`, and not in the error it reports,
even when the server quotes the key back (as real APIs do for a wrong one). The key is used:
the local OpenAI-style server sees it in the Authorization header."""
import glob
import http.server
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # (nosetests -P: no path adjustment)
from local_ros import free_port, listening, wait_for  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEVEL = os.path.join(os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(ROOT, "build")), "devel")
KEY = "sk-test-%d-secret" % os.getpid()


class EchoingApi(http.server.BaseHTTPRequestHandler):
    """Answers every chat completion with an error that quotes the key it was given."""
    seen = []

    def do_POST(self):
        self.rfile.read(int(self.headers.get("Content-Length", 0)))
        auth = self.headers.get("Authorization", "")
        EchoingApi.seen.append(auth)
        body = json.dumps({"error": {"message": "Incorrect API key provided: " + auth.replace("Bearer ", "")}})
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body.encode())

    def log_message(self, *args):
        pass


class ApiKeyTest(unittest.TestCase):
    def test_the_key_reaches_the_api_and_nothing_else(self):
        tmp = tempfile.mkdtemp()
        port = free_port()
        env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_LOG_DIR=os.path.join(tmp, "log"),
                   ROS_HOME=tmp, PATH="/usr/sbin:/usr/bin:/sbin:/bin", FLYAWARE_TEST_API_KEY=KEY,
                   PYTHONPATH=os.path.join(DEVEL, "lib", "python3", "dist-packages") + ":" + os.environ.get("PYTHONPATH", ""))
        api = http.server.HTTPServer(("127.0.0.1", 0), EchoingApi)
        threading.Thread(target=api.serve_forever, daemon=True).start()
        procs = []
        try:
            procs.append(subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            wait_for(lambda: listening(port), "rosmaster")
            bag = os.path.join(tmp, "all.bag")
            procs.append(subprocess.Popen(["rosbag", "record", "-a", "-O", bag], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            out = open(os.path.join(tmp, "node.out"), "w")
            node = subprocess.Popen([os.path.join(DEVEL, "lib", "flyaware", "physical_prior_server"),
                                     "_backend:=vlm", "_base_url:=http://127.0.0.1:%d/v1" % api.server_port,
                                     "_api_key_env:=FLYAWARE_TEST_API_KEY", "_timeout_s:=5", "_retries:=0"],
                                    env=env, stdout=out, stderr=subprocess.STDOUT)
            procs.append(node)
            wait_for(lambda: "/estimate_physical_prior" in subprocess.run(
                ["rosservice", "list"], env=env, capture_output=True, text=True).stdout, "the service")
            call = subprocess.run(["rosservice", "call", "/estimate_physical_prior",
                                   "{description: 'a can of soup', size_m: {x: 0.07, y: 0.07, z: 0.1}, "
                                   "shape_hint: cylinder}"], env=env, capture_output=True, text=True, timeout=60)
            self.assertEqual(call.returncode, 0, call.stderr)
            # The key was sent, the server quoted it, the node fell back and said why, redacted.
            self.assertIn("Bearer " + KEY, EchoingApi.seen)
            self.assertIn("knowledge_base", call.stdout)
            self.assertIn("Incorrect API key provided: ***", call.stdout)
            dump = subprocess.run(["rosparam", "dump"], env=env, capture_output=True, text=True, timeout=30)
            self.assertEqual(dump.returncode, 0, dump.stderr)
            self.assertIn("physical_prior_server", dump.stdout)
            wait_for(lambda: os.path.exists(bag + ".active") or os.path.exists(bag), "the bag")
        finally:
            for p in reversed(procs):
                p.send_signal(signal.SIGINT)
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    p.kill()
            api.shutdown()
        texts = {"service reply": call.stdout, "rosparam dump": dump.stdout}
        for path in glob.glob(os.path.join(tmp, "**", "*"), recursive=True):
            if os.path.isfile(path):
                texts[path] = open(path, "rb").read().decode("latin-1")
        self.assertTrue(any(p.endswith(".bag") for p in texts), "no bag was written: %s" % sorted(texts))
        self.assertTrue(any("Incorrect API key provided: ***" in t for p, t in texts.items() if p.endswith("node.out")),
                        "the node's warning is not in its output")
        for where, text in texts.items():
            self.assertNotIn(KEY, text, "the key is in " + where)


if __name__ == "__main__":
    unittest.main()
