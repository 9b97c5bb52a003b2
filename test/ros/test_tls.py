"""The VLM client verifies TLS: physical_prior_server asking an https endpoint whose certificate
no authority signed (self-signed, made here with openssl) refuses it before a request is sent,
falls back on its knowledge base and says why. The same server's reply over plain http is
accepted as the VLM's, so the refusal is the certificate's, not the reply's."""
import http.server
import json
import os
import signal
import ssl
import subprocess
import sys
import tempfile
import threading
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # (nosetests -P: no path adjustment)
from local_ros import free_port, listening, wait_for  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEVEL = os.path.join(os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(ROOT, "build")), "devel")
PRIOR = {"beta": 0.785, "alpha": [0.9, 0.9, 0.75], "density_kg_m3": 640, "rationale": "a full can of soup"}


class Api(http.server.BaseHTTPRequestHandler):
    """An OpenAI chat-completions endpoint that answers every request with PRIOR."""
    seen = []

    def do_POST(self):
        self.rfile.read(int(self.headers.get("Content-Length", 0)))
        Api.seen.append(self.path)
        body = json.dumps({"choices": [{"index": 0, "finish_reason": "stop",
                                        "message": {"role": "assistant", "content": json.dumps(PRIOR)}}]})
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body.encode())

    def log_message(self, *args):
        pass


class TlsTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.port = free_port()
        self.env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % self.port, ROS_HOME=self.tmp,
                        PATH="/usr/sbin:/usr/bin:/sbin:/bin", FLYAWARE_TEST_API_KEY="sk-test-tls",
                        PYTHONPATH=os.path.join(DEVEL, "lib", "python3", "dist-packages") + ":" +
                        os.environ.get("PYTHONPATH", ""))
        self.procs = [subprocess.Popen(["rosmaster", "--core", "-p", str(self.port)], env=self.env,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
        wait_for(lambda: listening(self.port), "rosmaster")
        self.servers = []

    def tearDown(self):
        for p in reversed(self.procs):
            p.send_signal(signal.SIGINT)
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
        for s in self.servers:
            s.shutdown()
            s.server_close()

    def serve(self, tls):
        server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Api)
        if tls:
            cert, key = os.path.join(self.tmp, "cert.pem"), os.path.join(self.tmp, "key.pem")
            subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1",
                            "-subj", "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1",
                            "-keyout", key, "-out", cert], check=True, capture_output=True, timeout=60)
            ctx = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
            ctx.load_cert_chain(cert, key)
            server.socket = ctx.wrap_socket(server.socket, server_side=True)
        threading.Thread(target=server.serve_forever, daemon=True).start()
        self.servers.append(server)
        return "%s://127.0.0.1:%d/v1" % ("https" if tls else "http", server.server_port)

    def ask(self, name, url):
        node = subprocess.Popen([os.path.join(DEVEL, "lib", "flyaware", "physical_prior_server"), "__name:=" + name,
                                 "_backend:=vlm", "_base_url:=" + url, "_api_key_env:=FLYAWARE_TEST_API_KEY",
                                 "_timeout_s:=5", "_retries:=0", "estimate_physical_prior:=" + name + "/prior"],
                                env=self.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.procs.append(node)
        service = "/%s/prior" % name
        wait_for(lambda: service in subprocess.run(["rosservice", "list"], env=self.env, capture_output=True,
                                                   text=True).stdout, "the service")
        call = subprocess.run(["rosservice", "call", service,
                               "{description: 'a can of soup', size_m: {x: 0.07, y: 0.07, z: 0.1}, "
                               "shape_hint: cylinder}"], env=self.env, capture_output=True, text=True, timeout=60)
        self.assertEqual(call.returncode, 0, call.stderr)
        return call.stdout

    def test_a_self_signed_certificate_is_refused_and_plain_http_is_the_same_reply_accepted(self):
        Api.seen = []
        plain = self.ask("prior_http", self.serve(tls=False))
        self.assertIn("vlm", plain)
        self.assertIn("640", plain)
        self.assertEqual(len(Api.seen), 1)
        Api.seen = []
        refused = self.ask("prior_https", self.serve(tls=True))
        self.assertIn("knowledge_base", refused)
        self.assertRegex(refused.lower(), "ssl|certificate", refused)
        self.assertEqual(Api.seen, [], "a request got through the TLS handshake")


if __name__ == "__main__":
    unittest.main()
