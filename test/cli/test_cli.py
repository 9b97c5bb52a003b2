"""Contract tests of `scripts/flyaware` (INTERFACES.md): JSON on stdout, SI units,
one `error: ...` line on stderr and exit 2 for bad input."""
import json
import math
import os
import subprocess
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.path.join(ROOT, "scripts", "flyaware")
BUILD_LIB = os.path.join(os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(ROOT, "build")), "devel", "lib", "flyaware")
# The simulator camera (config/sim.yaml) and world up in its optical frame for a level vehicle.
SIM_K = "616.1,616.1,319.5,239.5"
SIM_UP = "0,-0.766,-0.643"
MUG = next((p for p in (os.path.join(ROOT, "..", "shared", "data", "pcl", "table_scene_mug_stereo_textured.pcd"),
                        "/work/shared/data/pcl/table_scene_mug_stereo_textured.pcd") if os.path.exists(p)),
           "/nonexistent/mug.pcd")


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=60)


def ok(*args):
    p = run(*args)
    if p.returncode != 0:
        raise AssertionError("flyaware %s failed (%d): %s" % (" ".join(args), p.returncode, p.stderr))
    return json.loads(p.stdout)


def write(text, suffix):
    f = tempfile.NamedTemporaryFile("w", suffix=suffix, delete=False)
    f.write(text)
    f.close()
    return f.name


class CliContractTest(unittest.TestCase):
    def assertBadInput(self, *args):
        p = run(*args)
        self.assertEqual(p.returncode, 2, "expected exit 2 for %s, got %d: %s" % (args, p.returncode, p.stderr))
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertTrue(lines[0].startswith("error: "), p.stderr)
        self.assertEqual(p.stdout, "")
        return lines[0]

    def test_fk_ik_round_trip(self):
        theta = [0.3, 0.6, 0.9]
        p_e = ok("delta-fk", "--theta", ",".join(map(str, theta)))["p_E"]
        self.assertEqual(len(p_e), 3)
        self.assertLess(p_e[2], 0.0)
        back = ok("delta-ik", "--p", ",".join(repr(v) for v in p_e))["theta"]
        for a, b in zip(theta, back):
            self.assertAlmostEqual(a, b, places=9)

    def test_jacobian_matches_finite_difference(self):
        theta = [0.4, 0.5, 0.7]
        J = ok("delta-jacobian", "--theta", ",".join(map(str, theta)))["J"]
        self.assertEqual([len(r) for r in J], [3, 3, 3])
        h = 1e-6
        for j in range(3):
            tp, tm = list(theta), list(theta)
            tp[j] += h
            tm[j] -= h
            pp = ok("delta-fk", "--theta", ",".join(repr(v) for v in tp))["p_E"]
            pm = ok("delta-fk", "--theta", ",".join(repr(v) for v in tm))["p_E"]
            for i in range(3):
                self.assertAlmostEqual(J[i][j], (pp[i] - pm[i]) / (2 * h), places=6)

    def test_object_prior_cube(self):
        out = ok("object-prior", "--size", "0.1,0.1,0.1", "--density", "1000", "--beta", "1", "--alpha", "1,1,1")
        self.assertAlmostEqual(out["volume"], 1e-3, places=12)
        self.assertAlmostEqual(out["mass"], 1.0, places=9)
        self.assertAlmostEqual(out["inertia"][0][0], 0.01 / 6, places=12)
        self.assertEqual(out["inertia"][0][1], 0.0)

    def test_object_prior_analytic_cylinder(self):
        out = ok("object-prior", "--size", "0.1,0.1,0.16", "--density", "500", "--shape", "cylinder")
        r, h = 0.05, 0.16
        m = 500 * math.pi * r * r * h
        self.assertAlmostEqual(out["mass"], m, places=9)
        self.assertAlmostEqual(out["inertia"][2][2], 0.5 * m * r * r, places=12)

    def test_inertia_case(self):
        case = {"object": {"mass": 0.219, "inertia": [[2e-4, 0, 0], [0, 2e-4, 0], [0, 0, 1.5e-4]],
                           "p_EO": [0.0, 0.0, -0.06]}, "theta": [0.5, 0.5, 0.5]}
        out = ok("inertia", "--case", write(json.dumps(case), ".json"))
        self.assertAlmostEqual(out["mass"], 1.379 + 0.219, places=12)
        for key in ("com", "inertia", "K_k", "K_k_diag", "clamped"):
            self.assertIn(key, out)
        self.assertGreater(out["K_k_diag"][0], 1.0)
        self.assertFalse(out["clamped"])
        J = out["inertia"]
        for i in range(3):
            for j in range(3):
                self.assertAlmostEqual(J[i][j], J[j][i], places=15)
        unloaded = ok("inertia", "--case", write(json.dumps({"theta": [0.5, 0.5, 0.5]}), ".json"))
        self.assertEqual(unloaded["K_k_diag"], [1.0, 1.0, 1.0])

    def test_platform_override(self):
        path = write("mass_kg: 2.0\ninertia_kg_m2: [0.02, 0.02, 0.04]\np_MB_m: [0, 0, 0.05]\n", ".yaml")
        out = ok("inertia", "--platform", path, "--case", write('{"theta": [0.5, 0.5, 0.5]}', ".json"))
        self.assertEqual(out["mass"], 2.0)

    def test_margins(self):
        out = ok("margins")
        for key in ("mu_peak", "mu_peak_freq", "phase_margin_deg", "crossover_rad_s", "axes"):
            self.assertIn(key, out)
        self.assertEqual(sorted(out["axes"]), ["pitch", "roll", "yaw"])
        self.assertLess(out["mu_peak"], 1.0)  # the paper's bounds are verified
        # The shipped config/control.yaml: the mu-critical phase margin target of 55 deg.
        self.assertGreaterEqual(out["phase_margin_deg"], 55.0)
        wider = ok("margins", "--bounds", "7.0,6.3,1.6")
        self.assertGreater(wider["mu_peak"], out["mu_peak"])
        bode = ok("margins", "--bode", "true")["axes"]["roll"]["bode"]
        self.assertEqual(len(bode["freq_rad_s"]), len(bode["mu"]))

    def test_every_subcommand_answers_help(self):
        for cmd in ("delta-fk", "delta-ik", "delta-jacobian", "object-prior", "inertia", "gain-bounds",
                    "margins", "presense", "physical-prior"):
            for flag in ("--help", "-h"):
                p = run(cmd, flag)
                self.assertEqual(p.returncode, 0, "%s %s: %s" % (cmd, flag, p.stderr))
                self.assertTrue(p.stdout.startswith("usage: flyaware " + cmd + " "), p.stdout)
        # The required options are not needed for the usage.
        self.assertIn("--size l,w,h", run("object-prior", "--size", "1,2", "--help").stdout)
        self.assertIn("unknown subcommand", self.assertBadInput("no-such-command", "--help"))

    def test_bad_input_exits_2_with_one_error_line(self):
        self.assertBadInput("delta-fk", "--theta", "0.1,nan,0.2")
        self.assertBadInput("delta-fk", "--theta", "0.1,0.2")
        self.assertBadInput("delta-fk", "--theta", "0.1,2.0,0.2")
        self.assertBadInput("delta-ik", "--p", "0,0,-1")
        self.assertBadInput("delta-ik", "--p", "0,0,inf")
        self.assertBadInput("object-prior", "--size", "0.1,0.1,0.1", "--density", "-5", "--beta", "1", "--alpha", "1,1,1")
        self.assertBadInput("object-prior", "--size", "0.1,0.1,0.1", "--density", "abc", "--beta", "1", "--alpha", "1,1,1")
        self.assertBadInput("inertia", "--case", "/nonexistent/case.json")
        self.assertBadInput("inertia", "--case", write("{not json", ".json"))
        neg = {"object": {"mass": -0.2, "inertia": [[1e-4, 0, 0], [0, 1e-4, 0], [0, 0, 1e-4]], "p_EO": [0, 0, 0]},
               "theta": [0.5, 0.5, 0.5]}
        self.assertBadInput("inertia", "--case", write(json.dumps(neg), ".json"))
        notspd = {"object": {"mass": 0.2, "inertia": [[1e-4, 1e-3, 0], [0, 1e-4, 0], [0, 0, 1e-4]], "p_EO": [0, 0, 0]},
                  "theta": [0.5, 0.5, 0.5]}
        self.assertIn("symmetric positive definite",
                      self.assertBadInput("inertia", "--case", write(json.dumps(notspd), ".json")))
        self.assertBadInput("delta-fk", "--theta", "0,0,0", "--platform", "/nonexistent/platform.yaml")
        line = self.assertBadInput("delta-fk", "--theta", "0,0,0", "--platform", write("mass_kg: [1\n", ".yaml"))
        self.assertIn("malformed", line)
        self.assertBadInput("no-such-command")
        self.assertBadInput("margins", "--bounds", "0.5,1,1")
        self.assertBadInput("margins", "--control", "/nonexistent/control.yaml")
        self.assertBadInput("delta-fk", "--bogus", "1")

    # --- physical-prior (INTERFACES.md): the knowledge base and Eq. (3) ---
    def test_physical_prior_keys_and_eq3(self):
        out = ok("physical-prior", "--description", "a can of tomato soup", "--size", "0.066,0.066,0.101",
                 "--shape", "cylinder")
        for key in ("density_kg_m3", "density_range_kg_m3", "beta", "alpha", "mass_kg", "mass_stddev_kg",
                    "inertia_kg_m2", "matched", "confidence", "source"):
            self.assertIn(key, out)
        lo, hi = out["density_range_kg_m3"]
        self.assertLessEqual(lo, out["density_kg_m3"])
        self.assertLessEqual(out["density_kg_m3"], hi)
        self.assertAlmostEqual(out["beta"], math.pi / 4, places=12)
        volume = out["beta"] * 0.066 * 0.066 * 0.101
        self.assertAlmostEqual(out["mass_kg"], out["density_kg_m3"] * volume, places=9)  # Eq. (3)
        self.assertGreater(out["mass_stddev_kg"], 0.0)
        self.assertIn("soup", [m["entry"] for m in out["matched"]])
        self.assertTrue(out["source"])
        # The same numbers as object-prior with that density.
        eq3 = ok("object-prior", "--size", "0.066,0.066,0.101", "--density", repr(out["density_kg_m3"]),
                 "--shape", "cylinder")
        self.assertAlmostEqual(eq3["mass"], out["mass_kg"], places=12)
        for a, b in zip(sum(eq3["inertia"], []), sum(out["inertia_kg_m2"], [])):
            self.assertAlmostEqual(a, b, places=15)
        # An unknown object: the wide default, unsure.
        unknown = ok("physical-prior", "--description", "the zorblax", "--size", "0.1,0.1,0.1", "--shape", "box")
        self.assertEqual(unknown["matched"], [])
        self.assertLess(unknown["confidence"], 0.25)

    def test_physical_prior_knowledge_base_file(self):
        kb = write("version: 2\ndefault: {density_kg_m3: [100, 1000], source: s}\nentries:\n"
                   "  - {name: osmium, kind: contents, keywords: [zorblax], density_kg_m3: [20000, 22000], "
                   "source: a test entry}\n", ".yaml")
        out = ok("physical-prior", "--description", "the zorblax", "--size", "0.01,0.01,0.01", "--shape", "box",
                 "--knowledge-base", kb)
        self.assertGreater(out["density_kg_m3"], 20000)
        self.assertEqual(out["source"], "a test entry")

    def test_physical_prior_bad_input(self):
        base = ["physical-prior", "--size", "0.1,0.1,0.1", "--shape", "box"]
        self.assertIn("description", self.assertBadInput(*base, "--description", ""))
        self.assertBadInput(*base, "--description", "   ")
        good = ["--description", "a box of cereal"]
        self.assertBadInput("physical-prior", *good, "--size", "-0.1,0.1,0.1", "--shape", "box")
        self.assertBadInput("physical-prior", *good, "--size", "0.1,nan,0.1", "--shape", "box")
        self.assertBadInput("physical-prior", *good, "--size", "0.1,inf,0.1", "--shape", "box")
        self.assertBadInput("physical-prior", *good, "--size", "0.1,0.1", "--shape", "box")
        self.assertIn("shape", self.assertBadInput("physical-prior", *good, "--size", "0.1,0.1,0.1",
                                                   "--shape", "torus"))
        self.assertBadInput("physical-prior", *good, "--size", "0.1,0.1,0.1")
        self.assertBadInput(*base, *good, "--knowledge-base", "/nonexistent/kb.yaml")
        line = self.assertBadInput(*base, *good, "--knowledge-base", write("version: 2\nentries: [\n", ".yaml"))
        self.assertIn("malformed", line)
        self.assertIn("source", self.assertBadInput(*base, *good, "--knowledge-base", write(
            "version: 2\ndefault: {density_kg_m3: [100, 1000]}\nentries:\n"
            "  - {name: a, keywords: [a], density_kg_m3: [100, 500]}\n", ".yaml")))

    # --- presense (INTERFACES.md): a PNG pair rendered by the simulator, and a real PCD ---
    def _render(self, obj="coffee_can", distance="1.0"):
        d = tempfile.mkdtemp()
        tool = os.path.join(BUILD_LIB, "flyaware_presense_eval")
        p = subprocess.run([tool, "--objects", obj, "--distances", distance, "--yaws", "0",
                            "--save-dir", d], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        truth = json.loads(p.stdout)["detail"][0]["truth_size"]
        prefix = os.path.join(d, "%s_%sm_0deg" % (obj, distance.rstrip("0").rstrip(".")))
        return prefix + "_color.png", prefix + "_depth.png", truth

    def test_presense_eval_clutter_scenes(self):
        """The clutter benchmark's interface: fractions in [0, 1], a latency, per scene type."""
        tool = os.path.join(BUILD_LIB, "flyaware_presense_eval")
        p = subprocess.run([tool, "--scenes", "clutter", "--views", "5", "--seed", "3"],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        self.assertEqual(out["views"], 5)
        self.assertGreater(out["targets"], 0)
        for key in ("grounding_accuracy", "size_accuracy", "shape_accuracy"):
            self.assertGreaterEqual(out[key], 0.0)
            self.assertLessEqual(out[key], 1.0)
        self.assertGreater(out["latency_ms_median"], 0.0)
        self.assertEqual(set(out["per_scene_type"]), {"touching", "stacked", "lying", "mugs", "labels"})
        # A grounded target counts; the views' prompts name attributes of their targets.
        self.assertTrue(all(r["prompt"].startswith("the ") for r in out["detail"]))
        # Only an object the camera sees is named: its unoccluded pixels, counted by ray casts.
        self.assertTrue(all(r["target_visible_px"] >= 150 for r in out["detail"]), out["detail"])
        bad = subprocess.run([tool, "--scenes", "rubble"], capture_output=True, text=True, timeout=60)
        self.assertEqual(bad.returncode, 2)
        self.assertIn("error:", bad.stderr)

    def test_presense_from_png(self):
        color, depth, truth = self._render()
        out = ok("presense", "--color", color, "--depth", depth, "--intrinsics", SIM_K,
                 "--up", SIM_UP, "--prompt", "the red can of coffee beans")
        self.assertTrue(out["found"], out.get("reason"))
        self.assertEqual(out["box"]["frame"], "camera_optical")
        for est, tru in zip(out["box"]["size"], truth):
            self.assertLess(abs(est - tru) / tru, 0.1)
        R = out["box"]["rotation"]
        for i in range(3):
            self.assertAlmostEqual(sum(R[i][k] * R[i][k] for k in range(3)), 1.0, places=6)
        self.assertEqual(out["prior"]["source"], "knowledge_base")
        for key in ("density", "beta", "alpha"):
            self.assertIn(key, out["prior"])
        self.assertGreater(out["mass"], 0.219 * 0.75)
        self.assertLess(out["mass"], 0.219 * 1.25)
        self.assertEqual([len(r) for r in out["inertia"]], [3, 3, 3])
        self.assertGreater(out["latency_ms"], 0.0)
        # Nothing matching the prompt: found false with a reason, no box.
        miss = ok("presense", "--color", color, "--depth", depth, "--intrinsics", SIM_K,
                  "--up", SIM_UP, "--prompt", "the green ball")
        self.assertFalse(miss["found"])
        self.assertTrue(miss["reason"])
        self.assertNotIn("box", miss)

    @unittest.skipUnless(os.path.exists(MUG), "PCL test data not found")
    def test_presense_from_pcd(self):
        out = ok("presense", "--cloud", MUG, "--prompt", "the mug")
        self.assertTrue(out["found"], out.get("reason"))
        self.assertEqual(out["shape"], "cylinder")
        self.assertLess(abs(out["cylinder_radius"] - 0.0396), 0.003)

    def test_presense_bad_input(self):
        self.assertBadInput("presense", "--cloud", "/nonexistent/x.pcd", "--prompt", "the mug")
        self.assertBadInput("presense", "--cloud", write("not a pcd", ".pcd"), "--prompt", "the mug")
        self.assertBadInput("presense", "--prompt", "the mug")
        self.assertBadInput("presense", "--color", "/nonexistent/c.png", "--depth", "/nonexistent/d.png",
                            "--intrinsics", SIM_K, "--prompt", "x")
        self.assertBadInput("presense", "--color", "a.png", "--depth", "b.png", "--intrinsics", "1,2,3",
                            "--prompt", "x")
        self.assertBadInput("presense", "--color", "a.png", "--depth", "b.png", "--intrinsics", SIM_K,
                            "--depth-scale", "nan", "--prompt", "x")


if __name__ == "__main__":
    unittest.main()
