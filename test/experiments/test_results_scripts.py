#!/usr/bin/env python3
"""The scripts that turn experiment JSON into the tables (no simulator): merge_trials.py joins
runs over seed ranges into the row one run would give, and refuses what cannot be joined;
make_results.py writes the rows it is given, the Table IV trial-by-trial comparison and the
rate-loop margins, and "not run" where a JSON is missing, or with --keep the section of the
RESULTS.md already there."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
SCRIPTS = os.path.join(REPO, "scripts")
sys.path.insert(0, SCRIPTS)
# The package's generated messages (the adaptation probe imports them): `make test` runs this
# without the devel space's setup.bash.
BUILD = os.environ.get("FLYAWARE_BUILD_DIR", os.path.join(REPO, "build"))
sys.path.append(os.path.join(BUILD, "devel", "lib", "python3", "dist-packages"))
from trial_stats import ablation_summary, pick_place_summary  # noqa: E402
import make_results  # noqa: E402


def trial(seed, pos, att=0.03, success=True, obj=None, duration=24.5, moving=None):
    t = {"seed": seed, "pos_rmse_m": pos, "pos_max_m": 3 * pos, "att_rmse_rad": att, "att_max_rad": 4 * att,
         "success": success, "duration_s": duration}
    if obj:
        t["object"] = obj
    if moving:
        t["moving"] = {"pos_rmse_m": moving[0], "att_rmse_rad": moving[1], "samples": 2301, "tail_s": 1.0}
    return t


def pick_place_run(seed, per_object, controller="iags", commit="abc1234"):
    out = {"experiment": "pick-place", "commit": commit, "seed": seed, "controller": controller, "object": None}
    out.update(pick_place_summary(per_object, controller))
    return out


SOAK_NODE = {"rss_start_kb": 1000, "rss_end_kb": 1010, "rss_growth_pct_max": 1.0, "fds_start": 10, "fds_end": 10,
             "fd_growth_max": 0, "threads_start": 4, "threads_end": 4, "thread_growth_max": 0, "kept_up": False,
             "processes": 20, "missions": 20}
SOAK = {"missions": 20, "seed": 1, "failed": 0, "stalls": 0, "chains": 1, "wind_max_m_s": 3.0, "nodes": {
    "/mission": SOAK_NODE,
    "/presensing": dict(SOAK_NODE, kept_up=True, processes=1, rss_start_kb=100000, rss_after_first_kb=150000,
                        rss_end_kb=151500, rss_growth_after_first_pct=1.0,
                        rss_end_series_kb=[150000 + k * (100 if k < 10 else 5) for k in range(20)],
                        rss_growth_pct_max=50.0, fds_start=20, fds_after_first=22, fds_end=22, threads_start=8,
                        threads_after_first=9, threads_end=9)}}


def section(text, heading):
    """The text of RESULTS.md's section from `heading` to the next."""
    return text.split(heading, 1)[1].split("\n## ", 1)[0]


def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, script)] + list(args), cwd=REPO,
                          capture_output=True, text=True, timeout=60)


class InTempDir(unittest.TestCase):
    """Each test in a fresh directory of JSON inputs."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, data):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            json.dump(data, f)
        return path


class MergeTrials(InTempDir):

    def test_two_seed_ranges_give_the_row_of_one_run(self):
        first = {"coffee_can": [trial(1, 0.05), trial(2, 0.04)], "coke_can": [trial(1, 0.06), trial(2, 0.07, success=False)]}
        second = {"coffee_can": [trial(4, 0.03), trial(3, 0.045)], "coke_can": [trial(3, 0.05), trial(4, 0.055)]}
        a = self.write("a.json", pick_place_run(1, first))
        b = self.write("b.json", pick_place_run(3, second, commit="def5678"))
        out = os.path.join(self.dir, "merged.json")
        proc = run("merge_trials.py", out, a, b)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(out) as f:
            merged = json.load(f)
        whole = pick_place_summary({k: first[k] + second[k] for k in first}, "iags")
        self.assertEqual(merged["trials_total"], 8)
        self.assertAlmostEqual(merged["success_rate"], 7 / 8)
        self.assertAlmostEqual(merged["pos_rmse_m_mean"], whole["pos_rmse_m_mean"])
        self.assertAlmostEqual(merged["pos_rmse_m_std"], whole["pos_rmse_m_std"])
        self.assertEqual([t["seed"] for t in merged["per_object"]["coffee_can"]["trials"]], [1, 2, 3, 4])
        self.assertEqual(merged["commit"], "abc1234,def5678")
        self.assertEqual(merged["merged_from"], [1, 3])

    def test_ablation_runs_of_one_object_each_join_into_the_run_of_both(self):
        runs = {}
        for name, pos in (("coffee_can", 0.01), ("coke_can", 0.03)):
            trials = [trial(1, pos, obj=name, moving=(pos, 0.03)), trial(2, pos + 0.01, obj=name, moving=(pos, 0.03))]
            r = {"experiment": "ablation", "commit": "abc1234", "seed": 1, "object": name}
            r.update(ablation_summary(trials, "pre+dobm", "px4", "iags"))
            runs[name] = self.write("%s.json" % name, r)
        out = os.path.join(self.dir, "merged.json")
        proc = run("merge_trials.py", out, runs["coffee_can"], runs["coke_can"])
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(out) as f:
            merged = json.load(f)
        self.assertIsNone(merged["object"])
        self.assertEqual([(t["object"], t["seed"]) for t in merged["trials"]],
                         [("coffee_can", 1), ("coffee_can", 2), ("coke_can", 1), ("coke_can", 2)])
        self.assertAlmostEqual(merged["pos_rmse_m"], 0.025)
        self.assertAlmostEqual(merged["pos_max_m"], 3 * 0.04)

    def test_a_seed_twice_is_refused(self):
        a = self.write("a.json", pick_place_run(1, {"coffee_can": [trial(1, 0.05), trial(2, 0.04)]}))
        b = self.write("b.json", pick_place_run(2, {"coffee_can": [trial(2, 0.04)]}))
        out = os.path.join(self.dir, "merged.json")
        proc = run("merge_trials.py", out, a, b)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("seed twice", proc.stderr)
        self.assertFalse(os.path.exists(out))

    def test_replace_lets_a_later_run_of_a_seed_range_win(self):
        old = self.write("old.json", pick_place_run(1, {"coffee_can": [trial(1, 0.05), trial(2, 0.06), trial(3, 0.04)]},
                                                    commit="old1111"))
        new = self.write("new.json", pick_place_run(2, {"coffee_can": [trial(2, 0.03)]}, commit="new2222"))
        out = os.path.join(self.dir, "merged.json")
        proc = run("merge_trials.py", "--replace", out, old, new)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(out) as f:
            merged = json.load(f)
        trials = merged["per_object"]["coffee_can"]["trials"]
        self.assertEqual([(t["seed"], t["pos_rmse_m"], t["commit"]) for t in trials],
                         [(1, 0.05, "old1111"), (2, 0.03, "new2222"), (3, 0.04, "old1111")])
        self.assertAlmostEqual(merged["pos_rmse_m_mean"], 0.04)
        self.assertEqual(merged["commit"], "new2222,old1111")

    def test_different_controllers_are_refused(self):
        a = self.write("a.json", pick_place_run(1, {"coffee_can": [trial(1, 0.05)]}, controller="iags"))
        b = self.write("b.json", pick_place_run(2, {"coffee_can": [trial(2, 0.04)]}, controller="px4"))
        proc = run("merge_trials.py", os.path.join(self.dir, "merged.json"), a, b)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("controller", proc.stderr)


class MakeResults(InTempDir):
    def commit_lines(self, *flags):
        """{"- commit X": the line} of the RESULTS.md make_results.py writes."""
        return {x.split(":")[0]: x for x in self.results(*flags).splitlines() if x.startswith("- commit ")}

    def results(self, *flags):
        proc = run("make_results.py", *(flags + (self.dir,)))
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(os.path.join(self.dir, "RESULTS.md")) as f:
            return f.read()

    def ablation(self, base, variant, trials, commit="abc1234"):
        row = {"experiment": "ablation", "commit": commit, "variant": variant, "base": base,
               "pos_rmse_m": sum(t["pos_rmse_m"] for t in trials) / len(trials),
               "att_rmse_rad": sum(t["att_rmse_rad"] for t in trials) / len(trials),
               "pos_max_m": max(t["pos_max_m"] for t in trials), "att_max_rad": max(t["att_max_rad"] for t in trials),
               "success_rate": 1.0, "trials": trials}
        self.write("ablation_%s_%s.json" % (base, variant), row)

    def test_table2_shows_the_ideal_numbers_the_gains_and_the_best_controller(self):
        def hover(c, pos, roll, ideal=False):
            row = {"experiment": "hover", "commit": "abc1234", "controller": c, "pos_rmse_m": pos,
                   "pos_max_m": 2 * pos, "roll_rmse_rad": roll, "roll_max_rad": 2 * roll}
            if ideal:
                row["launch_args"] = {"fidelity": "false"}
            self.write("hover_%s%s.json" % (c, "_ideal" if ideal else ""), row)
        hover("px4", 0.100, 0.050)
        hover("iags", 0.080, 0.030)      # -20 % and -40 %: short of -28.2 %, beats -29.4 %
        hover("iags_dob", 0.060, 0.040)  # the best position
        hover("iags", 0.010, 0.008, ideal=True)
        text = section(self.results(), "## Table II:")
        self.assertIn("| IAGS (ours) | 0.0800 | 0.1600 | 0.0300 | 0.0600 | 0.0100 / 0.0080 |", text)
        self.assertIn("| IAGS + DOB (ours) | 0.0600 |", text)
        self.assertIn("pos RMSE: IAGS + DOB (ours) (0.0600)", text)
        self.assertIn("roll RMSE: IAGS (ours) (0.0300)", text)
        self.assertIn("IAGS: pos RMSE -20.0 % (short of the paper's -28.2 %), roll RMSE -40.0 % (beats the paper's -29.4 %)", text)

    def test_task2_gives_the_rate_loop_error_beside_the_feed_forward_one(self):
        def gate(c, rate, loop):
            self.write("gate_wind_%s.json" % c, {
                "experiment": "gate-wind", "commit": "abc1234", "controller": c, "pos_rmse_m": 0.04,
                "vel_rmse_m_s": 0.1, "att_rmse_rad": 0.04, "rate_rmse_rad_s": rate, "rate_loop_rmse_rad_s": loop,
                "passed_gate": True, "gate_clearance_m": 0.02, "gate_contacts": []})
        gate("px4", 0.30, 0.20)
        gate("iags", 0.27, 0.15)  # -10 % against the feed-forward rates, -25 % in the rate loop
        text = section(self.results(), "## Task 2:")
        self.assertIn("| iags | 0.0400 | 0.1000 | 0.0400 | 0.2700 | 0.1500 | True |", text)
        self.assertIn("rate -10.0 % (short of the paper's -20.3 %), rate loop -25.0 % (beats the paper's -20.3 %)", text)

    def test_table3_gives_each_fidelity_effect_alone(self):
        def inertia(name, inertia_err, conv):
            self.write(name, {"experiment": "inertia", "commit": "abc1234", "object": "coffee_can",
                              "final": {"mass": 0.001, "com": [0, 0, 0], "inertia": inertia_err, "com_error_m": 0.0005},
                              "presensing": {"mass": 0.0, "com": [0, 0, 0], "inertia": [0, 0, 0]},
                              "convergence_s": conv, "estimate_ready_s": 7.0})
        inertia("inertia.json", [0.001, 0.002, 0.003], 0.6)
        inertia("inertia_only_servo_play.json", [0.001, -0.006, 0.002], 0.62)
        table3 = section(self.results(), "## Table III:")
        self.assertIn("servo_play: |J_t| 0.600 %, |m_t| 0.100 %, 0.62 s", table3)
        self.assertNotIn("rotor_drag:", table3)  # not run: not listed

    def test_missing_experiments_are_listed_as_not_run(self):
        text = self.results()
        for heading in ("## Table II", "## Table IV", "## Rate-loop robustness"):
            self.assertIn(heading, text)
            self.assertIn("not run", section(text, heading))

    def test_table4_compares_pre_dobm_with_the_baseline_trial_by_trial(self):
        # Pre + DOBm is better on position in both trials; on whole-flight attitude only on the
        # coffee can, because the baseline's coke-can flight is longer; on equal windows in both.
        self.ablation("dob", "pre+dobm", [
            trial(1, 0.05, att=0.036, obj="coffee_can", duration=24.5, moving=(0.051, 0.037)),
            trial(1, 0.05, att=0.036, obj="coke_can", duration=24.5, moving=(0.051, 0.037))])
        self.ablation("dob", "baseline", [
            trial(1, 0.10, att=0.037, obj="coffee_can", duration=24.6, moving=(0.100, 0.038)),
            trial(1, 0.10, att=0.035, obj="coke_can", duration=26.0, moving=(0.100, 0.038))])
        text = self.results()
        self.assertIn("| dob | pre+dobm | 0.0500 | 0.1500 | 0.0360 | 0.1440 |", text)
        line = [x for x in text.splitlines() if x.startswith("- dob base:")]
        self.assertEqual(len(line), 1, text)
        self.assertIn("pos RMSE 2/2", line[0])
        self.assertIn("att RMSE 1/2", line[0])
        self.assertIn("equal windows: pos 2/2, att 2/2", line[0])
        self.assertIn("flight 24.50 s against 25.30 s", line[0])
        self.assertFalse([x for x in text.splitlines() if x.startswith("- px4 base:")])

    def test_task1_compares_iags_with_px4_by_object_and_seed(self):
        # IAGS lower in two of the three trials both placed; the fourth (seed 3) failed for PX4.
        px4 = {"coffee_can": [trial(1, 0.010), trial(2, 0.012), trial(3, 0.011, success=False)],
               "coke_can": [trial(1, 0.010)]}
        iags = {"coffee_can": [trial(1, 0.008), trial(2, 0.013), trial(3, 0.009)], "coke_can": [trial(1, 0.009)]}
        a, b = pick_place_run(1, px4, "px4"), pick_place_run(1, iags, "iags")
        self.write("pick_place_px4.json", a)
        self.write("pick_place_iags.json", b)
        text = self.results()
        line = [x for x in text.splitlines() if x.startswith("Ours: IAGS")]
        self.assertEqual(len(line), 1, text)
        self.assertIn("RMSE mean by %+.2f %% and its std by %+.2f %%" % (
            100 * (b["pos_rmse_m_mean"] / a["pos_rmse_m_mean"] - 1),
            100 * (b["pos_rmse_m_std"] / a["pos_rmse_m_std"] - 1)), line[0])
        self.assertIn("(3 placed by both), IAGS has the lower pos RMSE in 2, pos max in 2", line[0])

    def test_flight_results_before_the_tracking_options_are_marked(self):
        # 7536386 is the parent of 3494c88, which turned the options on; sysid does not fly them.
        self.write("track_px4.json", {"commit": "7536386"})
        self.write("demo.json", {"commit": "3494c88"})
        self.write("sysid.json", {"commit": "d4cc443"})
        lines = self.commit_lines()
        self.assertIn("without the tracking options", lines["- commit 7536386"])
        self.assertNotIn("tracking options", lines["- commit 3494c88"])
        self.assertNotIn("without", lines["- commit d4cc443"])

    def test_flights_with_a_release_before_the_lift_at_the_let_go_are_marked(self):
        # 5ff5756 is the parent of d4fce57, from which the cup rises off the object at the
        # let-go; the identification (no release) of an earlier commit is not marked, nor a flight
        # after it.
        self.write("track_px4.json", {"commit": "5ff5756"})
        self.write("demo.json", {"commit": "d659d72"})
        self.write("sysid.json", {"commit": "1b19923"})
        lines = self.commit_lines()
        self.assertIn("without the lift at the let-go", lines["- commit 5ff5756"])
        self.assertNotIn("without", lines["- commit d659d72"])
        self.assertNotIn("without", lines["- commit 1b19923"])

    def test_flights_with_a_release_before_the_unload_are_marked(self):
        # abcf06f is the parent of 73e4cdd, which turned the unload at the let-go on; the
        # adaptation (no release) of an earlier commit is not marked, nor a flight at 73e4cdd.
        self.write("track_px4.json", {"commit": "73e4cdd"})
        self.write("demo.json", {"commit": "abcf06f"})
        self.write("adaptation.json", {"commit": "b16bfaa"})
        lines = self.commit_lines()
        self.assertIn("without the unload at the let-go", lines["- commit abcf06f"])
        self.assertNotIn("tracking options", lines["- commit abcf06f"])
        self.assertNotIn("without", lines["- commit b16bfaa"])
        self.assertNotIn("without the unload", lines["- commit 73e4cdd"])
        # Regenerated with --keep over its own RESULTS.md, the line keeps one mark.
        again = [x for x in self.results("--keep").splitlines() if x.startswith("- commit abcf06f")]
        self.assertEqual(again, [lines["- commit abcf06f"]])

    def test_keep_carries_the_sections_without_inputs_with_their_commits(self):
        hover = {"commit": "abc1234", "pos_rmse_m": 0.0411, "pos_max_m": 0.1165, "roll_rmse_rad": 0.0395, "roll_max_rad": 0.1008}
        self.write("hover_px4.json", hover)
        self.ablation("px4", "baseline", [trial(1, 0.10, obj="coffee_can")])
        self.results()
        os.remove(os.path.join(self.dir, "hover_px4.json"))
        self.ablation("px4", "pre+dobm", [trial(1, 0.05, obj="coffee_can")], commit="def5678")
        for _ in range(2):  # a second --keep neither drops nor doubles what it carried
            text = self.results("--keep")
            table2 = section(text, "## Table II:")
            self.assertIn("| PX4 v1.14 (rate PID) | 0.0411 | 0.1165 | 0.0395 | 0.1008 |", table2)
            self.assertEqual(table2.count("Carried over unchanged"), 1, table2)
            table4 = section(text, "## Table IV")
            self.assertNotIn("Carried over", table4)
            self.assertIn("| px4 | pre+dobm | 0.0500 |", table4)
            lines = {x.split(":")[0]: x for x in text.splitlines() if x.startswith("- commit ")}
            self.assertEqual(lines["- commit abc1234"], "- commit abc1234: ablation_px4_baseline, hover_px4")
            self.assertEqual(lines["- commit def5678"], "- commit def5678: ablation_px4_pre+dobm")
        # Without --keep the missing experiment is not run again.
        self.assertIn("not run", section(self.results(), "## Table II:"))

    def test_keep_carries_a_subsection_without_inputs_beside_a_regenerated_one(self):
        self.write("soak.json", dict(SOAK, commit="abc1234"))
        case = {"fault": "esc_lost", "phase": "carrying", "survived": True, "max_excursion_m": 0.3,
                "impact_speed_m_s": 0.0, "object_lost": False, "detect_s": 0.05, "reason": "held",
                "mission_phase": "done"}
        self.write("faults.json", {"commit": "abc1234", "injected": 1, "survived": 1, "faults": [case]})
        self.results()
        os.remove(os.path.join(self.dir, "soak.json"))
        self.write("faults.json", {"commit": "def5678", "injected": 1, "survived": 1,
                                   "faults": [dict(case, max_excursion_m=0.07, reason="fallback")]})
        for _ in range(2):  # a second --keep neither drops nor doubles what it carried
            text = self.results("--keep")
            rel = section(text, "## Reliability")
            soak = rel.split("### Soak")[1].split("###")[0]
            self.assertIn("--missions 20 --seed 1` (commit abc1234)", soak)
            self.assertEqual(soak.count("Carried over unchanged"), 1, soak)
            faults = rel.split("### Faults in flight")[1]
            self.assertNotIn("Carried over", faults)
            self.assertIn("| esc_lost | carrying | yes | 0.070 |", faults)
            self.assertLess(rel.index("### Soak"), rel.index("### Faults in flight"))
            lines = {x.split(":")[0]: x for x in text.splitlines() if x.startswith("- commit ")}
            self.assertEqual(lines["- commit abc1234"].split(" (")[0], "- commit abc1234: soak")
            self.assertEqual(lines["- commit def5678"].split(" (")[0], "- commit def5678: faults")

    def test_the_sanitizer_run_is_given_with_its_failures(self):
        self.write("sanitize.json", {"commit": "abc1234", "gtests": 51, "cli_tests": True,
                                     "rostests": ["flight.test"], "failed": [], "seconds": 1046})
        rel = section(self.results(), "## Reliability")
        self.assertIn("`make test-sanitize` (commit abc1234)", rel)
        self.assertIn("51 gtests", rel)
        self.assertIn("**0 failed, no sanitizer finding**", rel)
        self.assertIn("17.4 min", rel)
        self.write("sanitize.json", {"commit": "abc1234", "gtests": 51, "cli_tests": True,
                                     "rostests": ["flight.test"], "failed": ["test_mixer"], "seconds": 60})
        self.assertIn("**1 failed (test_mixer)**", section(self.results(), "## Reliability"))

    def test_the_soak_tables_kept_up_nodes_past_their_first_mission(self):
        self.write("soak.json", dict(SOAK, commit="abc1234"))
        soak = section(self.results(), "## Reliability").split("### Soak")[1]
        self.assertIn("20 consecutive Task 1 missions", soak)
        self.assertIn("`/presensing` and the master stayed up", soak)
        rows = [x for x in soak.splitlines() if x.startswith("| /")]
        # The slope of the second half: 5 kB per mission, past the first half's 100.
        self.assertEqual(rows[0], "| /presensing | kept up (20 missions) | 100000 | 150000 | 151500 | +1.0 % | +5.0 "
                                  "| +50.0 % | 20 -> 22 -> 22 | 8 -> 9 -> 9 |")
        self.assertEqual(rows[1], "| /mission | one per mission | 1000 | - | 1010 | - | - | +1.0 % | 10 -> 10 (+0) "
                                  "| 4 -> 4 (+0) |")

    def test_a_commit_lines_marks_are_not_part_of_its_names(self):
        head = ("- commit abc1234: faults (**flown in the ideal simulator**)\n"
                "- commit def5678: hover_px4, soak (**without the tracking options; flown in the ideal simulator**)\n"
                "- commit 0123456: sysid")
        self.assertEqual(make_results.commit_lines(head),
                         {"abc1234": ["faults"], "def5678": ["hover_px4", "soak"], "0123456": ["sysid"]})

    def test_table3_gives_the_adaptation_of_all_eight_and_not_of_one_object(self):
        self.write("adaptation.json", {"experiment": "adaptation", "commit": "abc1234", "object": None, "prior_error": -0.1,
                                       "final_mass_abs_mean": 0.00416, "final_inertia_abs_max": 0.0239,
                                       "convergence_s_max": 0.58})
        table3 = section(self.results(), "## Table III:")
        self.assertIn("the prior's mass -10 % off): final |m_t| error mean 0.42 %, |J_t| error max 2.39 %, "
                      "convergence max 0.58 s.", table3)
        # A run of one object (no aggregate over the eight) is not reported as one.
        self.write("adaptation.json", {"experiment": "adaptation", "commit": "abc1234", "object": "coke_can",
                                       "final": {"mass": 0.01}, "convergence_s": 0.3})
        self.assertNotIn("Post-grasp adaptation", section(self.results(), "## Table III:"))

    def test_margins_per_axis_beside_the_paper(self):
        axis = {"bound": 3.5, "crossover_rad_s": 28.7, "phase_margin_deg": 71.9, "gain_margin_db": 1e9, "mu_peak": 0.877,
                "mu_peak_freq": 20.0, "critical_gain_ratio": 3.5, "critical_phase_margin_deg": 51.7,
                "critical_crossover_rad_s": 87.5}
        margins = {"axis": "roll", "mu_peak": 0.877, "phase_margin_deg": 51.7, "crossover_rad_s": 87.5,
                   "frequency_range_rad_s": [1.0, 600.0], "axes": {"roll": axis},
                   "plant": {"K_m": 0.994, "tau_m_s": 0.0294, "delay_s": 0.002}}
        self.write("margins.json", margins)
        text = self.results()
        self.assertIn("| roll | 28.7 | 71.9 | inf | 3.50 | 0.877 at 20.0 | 51.7 at 87.5 |", text)
        self.assertIn("52.4 deg at 41.5 rad/s", text)

    def test_faults_are_tabled_with_the_unsurvived_marked(self):
        case = {"fault": "imu_dropout_2s", "phase": "carrying", "survived": True, "object_lost": False,
                "max_excursion_m": 0.0206, "impact_speed_m_s": 0.0, "detect_s": 0.004,
                "reason": "rate_controller: IMU lost: flying on the motion capture's body rates",
                "mission_phase": "done", "mission_failed": False, "mission_reason": "placed"}
        lost = dict(case, fault="motor_70pct", survived=False, object_lost=True, detect_s=float("nan"),
                    reason="", mission_phase="abort", mission_failed=True, mission_reason="lift timed out")
        self.write("faults.json", {"experiment": "faults", "commit": "abc1234", "controller": "iags",
                                   "object": "coffee_can", "injected": 2, "survived": 1, "faults": [case, lost]})
        text = section(self.results(), "## Reliability")
        self.assertIn("**1 of 2 survived.**", text)
        self.assertIn("| imu_dropout_2s | carrying | yes | 0.021 | 0.00 | no | 0.004 | rate_controller: IMU lost", text)
        self.assertIn("| motor_70pct | carrying | **no** | 0.021 | 0.00 | yes | - | not reported | abort: lift timed out |", text)
        # Each case not survived is listed with why (or that it is not explained).
        self.assertIn("Not survived: motor_70pct at carrying: not explained here.", text)


class ProbeResultTest(unittest.TestCase):
    """A probe writes its result all at once: one that fails (or is stopped) while writing leaves
    no result, which the experiment reports as such, rather than half of one."""

    def test_a_result_that_cannot_be_written_leaves_no_file(self):
        from probe_util import write_json
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "result.json")
            with self.assertRaises(TypeError):
                write_json(out, {"pos_rmse_m": 0.03, "bad": object()})
            self.assertEqual(os.listdir(tmp), [])
            write_json(out, {"pos_rmse_m": 0.03})
            with open(out) as f:
                self.assertEqual(json.load(f), {"pos_rmse_m": 0.03})
            self.assertEqual(os.listdir(tmp), ["result.json"])


class AdaptationProbeLateTest(unittest.TestCase):
    """The adaptation probe reports a window that starts after the first tick (it connected late,
    so its convergence time would count from then), and does not on a window from the start."""

    @staticmethod
    def probe(first_stamp_s, last_stamp_s=0.5, mass_error=0.01):
        from adaptation_probe import Probe
        from flyaware.msg import SystemInertia
        p = Probe.__new__(Probe)  # its state only: no ROS node, no subscriptions
        p.duration, p.est, p.truth = 5.0, {}, {}
        for k in range(int(round(first_stamp_s * 100)), int(round(last_stamp_s * 100)) + 1):
            s = k / 100.0
            truth = SystemInertia(mass_kg=2.0, inertia_kg_m2=[0.02, 0, 0, 0, 0.02, 0, 0, 0, 0.04])
            truth.com_m.z = 0.05
            est = SystemInertia(mass_kg=2.0 * (1.0 + mass_error), inertia_kg_m2=truth.inertia_kg_m2)
            est.com_m.z = 0.05
            p.truth[s], p.est[s] = truth, est
        return p

    def test_a_window_from_the_first_tick_is_not_late(self):
        r = self.probe(0.01).finish()
        self.assertNotIn("probe_late_s", r)
        self.assertEqual(r["samples"], 50)
        self.assertAlmostEqual(r["convergence_s"], 0.01)
        self.assertAlmostEqual(r["final"]["mass"], 0.01)

    def test_a_window_from_later_is_reported_with_its_first_stamp(self):
        r = self.probe(2.22, 3.0).finish()
        self.assertAlmostEqual(r["probe_late_s"], 2.22)
        self.assertAlmostEqual(r["convergence_s"], 2.22)


if __name__ == "__main__":
    unittest.main()
