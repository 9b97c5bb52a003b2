#!/usr/bin/env python3
"""make_results.py [--keep] [RESULTS_DIR]: writes RESULTS_DIR/RESULTS.md from the *.json of
`make bench` there: our numbers beside the paper's, laid out like its tables. Experiments whose
JSON is missing are listed as not run; with --keep, a section none of whose inputs is in
RESULTS_DIR is copied from the RESULTS.md already there, marked so, with its commit lines (for
re-running some experiments without the hours the others take)."""
import json
import os
import re
import subprocess
import sys

# The paper's numbers, all in one place: Table II (pos RMSE, pos max, roll RMSE, roll max), Table
# III's relative errors, Table IV (pos RMSE / pos max / att RMSE / att max), Task 1's gains, the
# pre-sensing size accuracy and the rate loop's mu-critical margin.
PAPER = {
    "table2": {"px4": (0.143, 0.307, 0.099, 0.200), "l1": (0.120, 0.259, 0.080, 0.184),
               "iags": (0.103, 0.212, 0.070, 0.143)},
    "table3": {"presensing": {"mass": -0.0238, "com": [-0.1533, -0.1533, -0.2193], "inertia": [-0.0849, -0.0808, -0.0036]},
               "final": {"mass": -0.0036, "com": [-0.0227, -0.0227, 0.0198], "inertia": [-0.0045, -0.0039, -5.19e-5]}},
    "table4": {("px4", "pre+dobm"): "0.064 / 0.141 / 0.062 / 0.298", ("px4", "pre"): "0.071 / 0.150 / 0.058 / 0.293",
               ("px4", "dobm"): "0.087 / 0.291 / 0.097 / 0.307", ("px4", "baseline"): "0.087 / 0.291 / 0.097 / 0.307",
               ("dob", "pre+dobm"): "0.052 / 0.137 / 0.042 / 0.193", ("dob", "pre"): "0.059 / 0.151 / 0.046 / 0.170",
               ("dob", "dobm"): "0.071 / 0.147 / 0.067 / 0.220", ("dob", "baseline"): "0.071 / 0.147 / 0.067 / 0.220"},
    "task1_rmse_mean_gain": "17.47 %", "task1_rmse_std_gain": "59.91 %",
    # The paper's gains of IAGS against PX4 (Sec. IV): Table II (y position and attitude RMSE),
    # Task 1 (pos RMSE mean and std), Task 2 (pos, vel, att and rate RMSE).
    "gains": {"table2": {"pos_rmse_m": -0.282, "roll_rmse_rad": -0.294},
              "task1": {"pos_rmse_m_mean": -0.1747, "pos_rmse_m_std": -0.5991},
              "task2": {"pos_rmse_m": -0.0945, "vel_rmse_m_s": -0.097, "att_rmse_rad": -0.1725,
                        "rate_rmse_rad_s": -0.2035, "rate_loop_rmse_rad_s": -0.2035}},
    "size_accuracy": "90.6 %",
    "margin": "52.4 deg at 41.5 rad/s",
}

# The commit that turned the tracking options on by default, and the results that fly with them.
OPTIONS_ON_SINCE = "3494c88"
FLIGHT_RESULTS = ("ablation_", "adaptation", "demo", "gate_wind_", "hover_", "inertia", "pick_place_", "track_")
# The commit that turned the unload at the let-go on by default, and the results whose flights
# let go of an object (the grasp mission's place and release).
UNLOAD_ON_SINCE = "73e4cdd"
RELEASE_RESULTS = ("ablation_", "demo", "pick_place_", "track_")
# The commit from which the cup rises off the object at the let-go and an unconfirmed release
# aborts clear of the table, and the results whose flights let go of an object.
LIFT_SINCE = "d4fce57"
LIFT_RESULTS = RELEASE_RESULTS + ("iags_form_pick_place_", "mavlink_path_pick_place_", "faults", "soak")
# The commit that turned the simulator's fidelity effects on by default, and the results flown in
# the simulator (an earlier commit's flew the ideal one).
FIDELITY_ON_SINCE = "e6761f8"
SIM_FLIGHT_RESULTS = FLIGHT_RESULTS + ("iags_form_", "mavlink_path_", "faults", "soak", "sysid", "sim_check")
# A commit line's marks: results of these names measured before `since` lack what it turned on.
MARKS = ((OPTIONS_ON_SINCE, FLIGHT_RESULTS, "without the tracking options"),
         (UNLOAD_ON_SINCE, RELEASE_RESULTS, "without the unload at the let-go"),
         (LIFT_SINCE, LIFT_RESULTS, "without the lift at the let-go"),
         (FIDELITY_ON_SINCE, SIM_FLIGHT_RESULTS, "flown in the ideal simulator"))


# The sections of RESULTS.md in order, and the names (prefixes) of the files each is made from.
SECTIONS = (("## Pre-sensing", ("presense_eval.", "perception_bench.", "real_frames.", "presense_clutter.",
                                "presense_clutter_lccp.", "real_frames_lccp.")),
            ("## Physical prior", ("prior_products.",)),
            ("## Table III:", ("inertia.", "inertia_", "adaptation.")),
            ("## Rate-loop", ("margins.", "sysid.")),
            ("## Table II:", ("hover_",)),
            ("## Task 1", ("pick_place_",)),
            ("## Task 2", ("gate_wind_",)),
            ("## Table IV", ("ablation_",)),
            ("## IAGS forms", ("iags_form_",)),
            ("## The MAVLink path", ("mavlink_path_",)),
            ("## Simulator fidelity", ("sim_check.",)),
            ("## Simulator (", ("sim_bench.",)),
            ("## Inner-loop latency", ("loop_latency_",)),
            ("## Experiment sweeps", ("sweep_throughput.",)),
            ("## Reliability", ("sanitize.", "fuzz.", "soak.", "faults.")),
            ("## Plots", ("tracking_controllers.", "track_", "demo", "bode.")),
            ("## Core", ("core_bench.",)))
CARRIED = "(Carried over unchanged from the RESULTS.md generated at commit %s: none of this section's inputs was in results/.)\n"
# Subsections a section regenerates one by one: an old one whose inputs are missing is carried.
SUBSECTIONS = (("### Sanitizers", ("sanitize.",)), ("### Fuzzed parsers", ("fuzz.",)), ("### Soak", ("soak.",)),
               ("### Faults in flight", ("faults.",)))
COMMIT_LINE = re.compile(r"^- commit (\S+): (.*?)( \(\*\*[^*]*\*\*\))?$")  # (the marks of MARKS dropped)


def measured_before(commits, since):
    """True if one of the (comma-separated) commits does not contain `since`; False when git
    cannot tell (a commit unknown here)."""
    for c in commits.split(","):
        r = subprocess.run(["git", "merge-base", "--is-ancestor", since, c.strip()],
                           capture_output=True, cwd=os.path.dirname(os.path.abspath(__file__)))
        if r.returncode == 1:
            return True
    return False


def load(results, name):
    p = os.path.join(results, name)
    return json.load(open(p)) if os.path.exists(p) else None


def table(out, header, rows, after):
    """A Markdown table of the rows under its header, then `after`; "not run" without rows."""
    if rows:
        out.append(header)
        out.extend(rows)
        out.append(after)
    else:
        out.append("not run\n")


def pct(v):
    return "%+.2f %%" % (100.0 * v)


def placed_pairs(ours, theirs):
    """The placed trials of two runs paired by object and seed; each input as (object, trial)."""
    mine = {(o, t["seed"]): t for o, t in theirs if t.get("success") and "seed" in t}
    return [(t, mine[(o, t["seed"])]) for o, t in ours
            if t.get("success") and "seed" in t and (o, t["seed"]) in mine]


def wins(pairs, get):
    """In how many pairs the first has the lower value."""
    return sum(1 for a, b in pairs if get(a) < get(b))


def task1_ours(px4, iags):
    """Our Task 1 against the paper's claim: the change of the RMSE mean and std, and the trials
    paired by object and seed in which IAGS has the lower error."""
    if not px4 or not iags or not px4["pos_rmse_m_mean"] or not px4["pos_rmse_m_std"]:
        return ""
    trials = lambda run: [(name, t) for name, o in run["per_object"].items() for t in o["trials"]]
    pairs = placed_pairs(trials(iags), trials(px4))
    n = {k: wins(pairs, lambda t: t[k]) for k in ("pos_rmse_m", "pos_max_m", "att_rmse_rad", "att_max_rad")}
    paired_mean = lambda k: sum(p[k]["pos_rmse_m"] for p in pairs) / len(pairs) if pairs else float("nan")
    return ("\nOurs: IAGS changes the RMSE mean by %+.2f %% and its std by %+.2f %% against PX4. Paired by object and "
            "seed (%d placed by both), IAGS has the lower pos RMSE in %d, pos max in %d, att RMSE in %d, att max in %d; "
            "over those trials alone its RMSE mean changes by %+.2f %%.\n" % (
                100 * (iags["pos_rmse_m_mean"] / px4["pos_rmse_m_mean"] - 1),
                100 * (iags["pos_rmse_m_std"] / px4["pos_rmse_m_std"] - 1), len(pairs), n["pos_rmse_m"],
                n["pos_max_m"], n["att_rmse_rad"], n["att_max_rad"], 100 * (paired_mean(0) / paired_mean(1) - 1)))


def paired_line(base, ours, baseline):
    """Table IV's Pre + DOBm and Baseline rows compared per trial, paired by object and seed."""
    if not ours or not baseline:
        return ""
    trials = lambda run: [(t.get("object"), t) for t in run["trials"]]
    pairs = placed_pairs(trials(ours), trials(baseline))
    if not pairs:
        return ""
    def won(get):
        return "%d/%d" % (wins(pairs, get), len(pairs))
    mean = lambda xs: sum(xs) / len(xs)
    equal = ""
    if all("moving" in a and "moving" in b for a, b in pairs):
        equal = "; equal windows: pos %s, att %s" % (won(lambda t: t["moving"]["pos_rmse_m"]),
                                                    won(lambda t: t["moving"]["att_rmse_rad"]))
    return "- %s base: pos RMSE %s, pos max %s, att RMSE %s, att max %s%s; flight %.2f s against %.2f s" % (
        base, won(lambda t: t["pos_rmse_m"]), won(lambda t: t["pos_max_m"]), won(lambda t: t["att_rmse_rad"]),
        won(lambda t: t["att_max_rad"]), equal, mean([a["duration_s"] for a, _ in pairs]),
        mean([b["duration_s"] for _, b in pairs]))


def robustness(out, m, sysid):
    """Sec. V: the rate loop's margins and mu over the inertia bounds (scripts/flyaware margins),
    and the identified G_m (experiment sysid) beside the model the analysis uses."""
    out.append("## Rate-loop robustness and identification (Sec. V)\n")
    if not m:
        out.append("not run\n")
        return
    rows = []
    for axis in ("roll", "pitch", "yaw"):
        a = m["axes"].get(axis)
        if a:
            gm = "inf" if a["gain_margin_db"] >= 1e8 else "%.1f" % a["gain_margin_db"]
            rows.append("| %s | %.1f | %.1f | %s | %.2f | %.3f at %.1f | %.1f at %.1f |" % (
                axis, a["crossover_rad_s"], a["phase_margin_deg"], gm, a["bound"], a["mu_peak"], a["mu_peak_freq"],
                a["critical_phase_margin_deg"], a["critical_crossover_rad_s"]))
    p = m.get("plant", {})
    table(out, "| axis | crossover [rad/s] | phase margin [deg] | gain margin [dB] | inertia bound | mu peak at [rad/s] "
               "| mu-critical case: phase margin [deg] at crossover [rad/s] |\n|---|---:|---:|---:|---:|---:|---:|", rows,
          "\nmu over %g-%g rad/s with J_t / J_a and K_k co-varying in [1, bound] per axis (the bounds of "
          "platform.yaml): largest mu peak %.3f (robust if < 1); least mu-critical phase margin %.1f deg at %.1f "
          "rad/s (%s). Paper: mu < 1 over [1, 600] rad/s, %s. Plant of the analysis: K_m %.3f, "
          "tau_m %.1f ms, delay %.1f ms.\n" % (
              m["frequency_range_rad_s"][0], m["frequency_range_rad_s"][1], m["mu_peak"],
              m["phase_margin_deg"], m["crossover_rad_s"], m["axis"], PAPER["margin"], p.get("K_m", float("nan")),
              1e3 * p.get("tau_m_s", float("nan")), 1e3 * p.get("delay_s", float("nan"))))
    if sysid:
        out.append("Identified from a torque chirp per axis in the simulator (`scripts/experiment sysid`, commit %s): "
                   "K_m %.3f, tau_m %.1f ms (mean of %s).\n" % (
                       sysid.get("commit"), sysid["K_m"], 1e3 * sysid["tau_m_s"],
                       ", ".join("%s %.3f / %.1f ms" % (k, v["K_m"], 1e3 * v["tau_m_s"]) for k, v in sysid["axes"].items())))


def commit_line(commit, names):
    marks = [mark for since, prefixes, mark in MARKS
             if any(n.startswith(prefixes) for n in names) and measured_before(commit, since)]
    return "- commit %s: %s%s" % (commit, ", ".join(names), " (**%s**)" % "; ".join(marks) if marks else "")


def sections(text):
    """The text before the first section, and {section key: its text} (keys of SECTIONS)."""
    parts = re.split(r"^(?=## )", text, flags=re.M)
    found = {}
    for part in parts[1:]:
        key = next((k for k, _ in SECTIONS if part.startswith(k)), None)
        if key:
            found[key] = part
    return parts[0], found


def commit_lines(head):
    """{commit: [experiment names]} from the commit lines of a RESULTS.md head."""
    return {m.group(1): m.group(2).split(", ") for m in map(COMMIT_LINE.match, head.split("\n")) if m}


def keep_missing(new, old, files):
    """The new RESULTS.md text with every section none of whose inputs is among `files` taken
    from the old text (marked, unless it already was), and the old commit lines of those inputs."""
    claims = lambda name: next((k for k, prefixes in SECTIONS if (name + ".").startswith(prefixes)), None)
    present = lambda prefixes: any(f.startswith(prefixes) for f in files)
    new_head, new_parts = sections(new)
    old_head, old_parts = sections(old)
    at = re.search(r"at commit (\S+?);", old_head)
    carried = set()
    for key, prefixes in SECTIONS:
        if not present(prefixes) and key in old_parts:
            part = old_parts[key]
            if CARRIED.split("%s")[0] not in part:
                heading, _, body = part.partition("\n\n")
                part = "%s\n\n%s\n%s" % (heading, CARRIED % (at.group(1) if at else "unknown"), body)
            new_parts[key] = part
            carried.add(key)
    kept_sub = set()  # the json prefixes of subsections carried into regenerated sections
    for key in new_parts:
        if key not in carried and key in old_parts:
            new_parts[key] = keep_subsections(new_parts[key], old_parts[key], files,
                                              at.group(1) if at else "unknown", kept_sub)
    commits = commit_lines(new_head)
    for c, names in commit_lines(old_head).items():
        kept = [n for n in names if n + ".json" not in files and
                (claims(n) in carried or (n + ".").startswith(tuple(kept_sub)))]
        if kept:
            commits[c] = sorted(set(commits.get(c, [])) | set(kept), key=lambda n: n + ".json")
    lines = new_head.split("\n")
    first = next((i for i, x in enumerate(lines) if COMMIT_LINE.match(x)), None)
    rest = [x for x in lines if not COMMIT_LINE.match(x)]
    if first is None:  # no JSON with a commit: the commit lines go after the opening paragraph
        first = next((i + 2 for i, x in enumerate(rest) if x.startswith("Generated by")), len(rest))
    head = rest[:first] + [commit_line(c, n) for c, n in commits.items()] + rest[first:]
    return "\n".join(head) + "".join(new_parts[k] for k, _ in SECTIONS if k in new_parts)


def keep_subsections(new, old, files, at, kept):
    """The regenerated section `new` with each subsection of SUBSECTIONS that it lacks, none of
    whose inputs is among `files`, taken from the old section (marked), in the old order; their
    json prefixes are added to `kept`."""
    split = lambda text: re.split(r"^(?=### )", text, flags=re.M)
    title = lambda chunk: chunk.split("\n", 1)[0]
    new_chunks, old_chunks = split(new), split(old)
    # A section carried whole before names the commit its text is from: its subsections keep it.
    marked = re.search(r"generated at commit (\S+?):", old_chunks[0])
    at = marked.group(1) if marked else at
    have = {title(c): c for c in new_chunks[1:]}
    out = [new_chunks[0]]
    for chunk in old_chunks[1:]:
        prefixes = next((p for h, p in SUBSECTIONS if title(chunk) == h), None)
        if title(chunk) in have:
            out.append(have.pop(title(chunk)))
        elif prefixes and not any(f.startswith(prefixes) for f in files):
            if CARRIED.split("%s")[0] not in chunk:
                heading, _, body = chunk.partition("\n\n")
                chunk = "%s\n\n%s\n%s" % (heading, CARRIED % at, body)
            out.append(chunk)
            kept.update(prefixes)
    out.extend(have.values())  # new subsections the old text had not
    return "".join(out)


def latency(out, results):
    """The inner loop's IMU-to-MotorCommand latency, separate processes against one manager."""
    runs = [(m, load(results, "loop_latency_%s.json" % m)) for m in ("processes", "nodelets")]
    if not all(r for _, r in runs):
        return
    (_, p), (_, n) = runs
    out.append("## Inner-loop latency (this machine)\n")
    out.append("From an IMU sample to its MotorCommand at %.0f Hz (`bench/loop_latency.launch`: the flight and "
               "rate controllers, wall time, no simulator; %d samples after a warm-up), as separate processes "
               "and as nodelets in one manager with the IMU source.\n" % (p["imu_rate_hz"], p["samples"]))
    rows = ["| %s | %.1f | %.1f | %.1f |" % (name, r["median_us"], r["p99_us"], r["max_us"])
            for name, r in (("separate processes", p), ("one manager", n))]
    table(out, "| | median [us] | 99th percentile [us] | max [us] |\n|---|---:|---:|---:|", rows,
          "\nRatio manager / processes (the same run): median %.2f, 99th percentile %.2f.\n" % (
              n["median_us"] / p["median_us"], n["p99_us"] / p["p99_us"]))


def sweeps(out, results):
    """Trials per hour one at a time and through GNU parallel (scripts/sweep_throughput.py)."""
    st = load(results, "sweep_throughput.json")
    if not st:
        return
    out.append("## Experiment sweeps (this machine, %d cores)\n" % st["cores"])
    out.append("`%s` run with `--jobs 1` and through GNU parallel with more jobs, one after the other in one "
               "run (`scripts/sweep_throughput.py`); the JSON of every run was %s.\n" % (
                   st["command"], "the same to the last bit" if st["same_json"] else "**not** the same"))
    rows = ["| %d | %.1f | %.0f | %.2f |" % (r["jobs"], r["wall_s"], r["trials_per_hour"], r["speedup"])
            for r in st["runs"]]
    table(out, "| jobs | wall [s] for %d trials | trials per hour | speed-up over 1 job |\n|---:|---:|---:|---:|" % st["trials"],
          rows, "")


def reliability(out, results):
    """The sanitizer run (make test-sanitize writes build-sanitize/sanitize.json) and fuzzing:
    executions, coverage and findings per target (make fuzz: build-fuzz/fuzz_results.json), each
    copied into results/ as sanitize.json and fuzz.json."""
    fz, sz = load(results, "fuzz.json"), load(results, "sanitize.json")
    if not (fz or sz or load(results, "soak.json") or load(results, "faults.json")):
        return
    out.append("## Reliability: sanitizers, fuzzed parsers, soak, faults in flight\n")
    if sz:
        out.append("### Sanitizers\n")
        out.append("`make test-sanitize` (commit %s): the project built with `-fsanitize=address,undefined "
                   "-fno-sanitize-recover=all`, then %d gtests (the in-process closed-loop flights among them), the CLI "
                   "contract tests and the rostest %s with the nodes built that way: **%d failed%s**. Build and run "
                   "took %.1f min on this 2-core machine.\n" % (
                       sz["commit"], sz["gtests"], ", ".join(sz["rostests"]), len(sz["failed"]),
                       (" (" + ", ".join(sz["failed"]) + ")") if sz["failed"] else ", no sanitizer finding",
                       sz["seconds"] / 60.0))
    if not fz:
        return
    out.append("### Fuzzed parsers\n")
    out.append("`make fuzz` (libFuzzer, ASan + UBSan, Debian's clang; seeds in `fuzz/corpus/`), each target "
               "run from its seeds and working corpus:\n")
    rows = ["| %s | %s | %s | %s | %s | %s | %s |" % (t["target"], format(t["executions"], ","), t["exec_per_s"], t["edges"],
                                                 t["features"], len(t["findings"]), t.get("run", ""))
            for t in fz["targets"]]
    table(out, "| target | executions | per second | edges | features | findings | run |\n|---|---:|---:|---:|---:|---:|---|",
          rows, "\nFindings of the earlier runs, fixed with regression tests (`fuzz/corpus/*/regression-*`): four "
          "PCD inputs that crashed PCL's reader or conversion, a control.yaml section given as a scalar that "
          "threw out of the parser, integers of presensing.yaml and sim.yaml beyond int's range (undefined "
          "behaviour).\n")


def slope(ys):
    """The least-squares slope of ys against 0, 1, ... (0 for fewer than two)."""
    n = len(ys)
    if n < 2:
        return 0.0
    mx, my = (n - 1) / 2.0, sum(ys) / float(n)
    return sum((i - mx) * (y - my) for i, y in enumerate(ys)) / sum((i - mx) ** 2 for i in range(n))


def soak_section(out, results):
    """The soak: consecutive Task 1 missions, failures, stalls and each node's resources."""
    sk = load(results, "soak.json")
    if not sk:
        return
    out.append("### Soak\n")
    kept = sorted(node for node, n in sk["nodes"].items() if n["kept_up"])
    out.append("`scripts/experiment soak --missions %d --seed %d` (commit %s): %d consecutive Task 1 missions with random "
               "objects, placements (within 0.1 m), seeds and a steady wind along y (up to %g m/s either way), IAGS; "
               "**%d failed, %d lockstep stalls**. %s stayed up for the whole soak%s (one process each, serving every "
               "mission); the simulator and the onboard nodes came up with each mission (grasp_mission.launch flies one). "
               "For a node kept up: its RSS at the start of the first mission, at the end of the first (past its "
               "first-use allocations), at the end of the last, the growth from the end of the first to the end of the "
               "last and the least-squares slope of the end-of-mission RSS over the second half of the missions. For "
               "every node: the largest "
               "growth within one mission.\n" % (
                   sk["missions"], sk["seed"], sk["commit"], sk["missions"], sk["wind_max_m_s"], sk["failed"],
                   sk["stalls"], ", ".join("`%s`" % n for n in kept) + " and the master",
                   "" if sk["chains"] == 1 else " of each of %d chains of missions" % sk["chains"]))
    dash = "-"
    rows = []
    for node, n in sorted(sk["nodes"].items(), key=lambda kv: (not kv[1]["kept_up"], kv[0])):
        if n["kept_up"]:
            rows.append("| %s | kept up (%d missions) | %d | %d | %d | %+.1f %% | %+.1f | %+.1f %% | %d -> %d -> %d | %d -> %d -> %d |" % (
                node, n["missions"], n["rss_start_kb"], n["rss_after_first_kb"], n["rss_end_kb"],
                n["rss_growth_after_first_pct"], slope(n["rss_end_series_kb"][len(n["rss_end_series_kb"]) // 2:]),
                n["rss_growth_pct_max"],
                n["fds_start"], n["fds_after_first"], n["fds_end"], n["threads_start"], n["threads_after_first"],
                n["threads_end"]))
        else:
            rows.append("| %s | one per mission | %d | %s | %d | %s | %s | %+.1f %% | %d -> %d (%+d) | %d -> %d (%+d) |" % (
                node, n["rss_start_kb"], dash, n["rss_end_kb"], dash, dash, n["rss_growth_pct_max"], n["fds_start"],
                n["fds_end"], n["fd_growth_max"], n["threads_start"], n["threads_end"], n["thread_growth_max"]))
    table(out, "| node | process | RSS first start [kB] | RSS after the first mission [kB] | RSS last end [kB] | growth after the first | slope [kB/mission] | largest growth in a mission | fds | threads |\n|---|---|---:|---:|---:|---:|---:|---:|---|---|",
          rows, "")


def faults_section(out, results):
    """Faults injected in flight: per fault and phase, survived, excursion, detection, reason."""
    fj = load(results, "faults.json")
    if not fj:
        return
    out.append("### Faults in flight\n")
    out.append("`scripts/experiment faults` (commit %s): Task 1 (%s, the %s); each fault injected once per phase "
               "(before the grasp: at the start of the descent onto the object; carrying: 0.5 s into the 4 m/s "
               "transport; release: as the object is set down; presensing: 0.2 s before the request) into the flight of "
               "the same seed, watched until %g s after the fault ends. Survived: no contact with the floor at 1 m/s "
               "or more, none with a table at 0.5 m/s or more, tilt under 1 rad. Detected: the first report after the "
               "fault (the rate controller's failsafe or late odometry, the aggregator holding its estimate, unloading, "
               "running on the commanded rotor speeds or naming a rotor short of thrust, pre-sensing's fallback, a mission abort, a "
               "respawn). **%d of %d survived.**\n" % (
                   fj["commit"], fj.get("controller", "iags").upper(), fj.get("object", "coffee_can").replace("_", " "),
                   4.0, fj["survived"], fj["injected"]))
    fmt = lambda v, f: "-" if v is None or (isinstance(v, float) and v != v) else f % v
    rows = ["| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
        c["fault"], c["phase"], "yes" if c["survived"] else "**no**",
        fmt(c.get("max_excursion_m"), "%.3f"), fmt(c.get("impact_speed_m_s"), "%.2f"),
        "yes" if c.get("object_lost") else "no", fmt(c.get("detect_s"), "%.3f"),
        (c.get("reason") or "not reported").replace("|", "/"),
        "%s%s" % (c.get("mission_phase", "-"), (": " + c["mission_reason"]) if c.get("mission_failed") else ""))
        for c in fj["faults"]]
    table(out, "| fault | phase | survived | max excursion [m] | contact speed [m/s] | object lost | detected after [s] | first report | mission |\n|---|---|---|---:|---:|---|---:|---|---|",
          rows, "")
    lost = ["%s at %s" % (c["fault"], c["phase"]) for c in fj["faults"] if not c["survived"]]
    if lost:
        out.append("Not survived: %s.\n" % "; ".join(
            "%s: %s" % (k, UNSURVIVED.get(k, "not explained here")) for k in lost))
    silent = sorted({c["fault"] for c in fj["faults"] if not c.get("reason")})
    if silent:
        out.append("Not reported: %s.\n" % "; ".join(
            "%s: %s" % (f, UNREPORTED.get(f, "no report; not explained here")) for f in silent))


# Why a case of scripts/experiment faults was not survived (RESULTS.md, Faults in flight).
UNSURVIVED = {
    # "FAULT at PHASE": "why", for a case of the committed faults.json that was not survived.
}

# Why a fault of scripts/experiment faults has no report (RESULTS.md, Faults in flight).
UNREPORTED = {
    "odom_delay_50ms": "the motion capture's driver stamps on receipt, so the delay is in no stamp; the rate "
                       "controller estimates it from the body rates (LatencyEstimator), which needs motion: set down "
                       "at the release and hovering after it, the vehicle moves too little to tell the lag apart "
                       "(where a case is not reported)",
    "servo_stall": "the mission holds the arm still, so a stalled servo stays where it is told to be: no tracking "
                   "error to see, and nothing changes",
    "gust_5m_s": "the position loop rejects it and nothing onboard names a wind (the DOB force is not judged); "
                 "before the grasp it pushes the vehicle off the object and the mission aborts with no grasp",
}


def header(out, results):
    """The title, the commit of each experiment and the option marks."""
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    out.append("# FlyAware results (simulation)\n")
    out.append("Generated by `make bench` (tables from the JSON in results/ at commit %s; each "
               "experiment's own commit is listed below). The paper's numbers are from its real-world "
               "experiments; ours from the MuJoCo simulator with sensor noise, same protocol where "
               "the paper gives one.\n" % commit)
    commits = {}
    for name in sorted(os.listdir(results)):
        if name.endswith(".json"):
            try:
                c = json.load(open(os.path.join(results, name))).get("commit")
            except (ValueError, AttributeError):
                c = None
            if c:
                commits.setdefault(c, []).append(name[:-5])
    for c, names in commits.items():
        out.append(commit_line(c, names))
    out.append("\nThe three tracking options of README.md (the body-rate feed-forward, the integral handover "
               "on a mass step, the pre-sensed payload from the touch) are on by default since commit %s; "
               "flight results of an earlier commit were measured without them. The unload at the let-go "
               "(README.md) is on by default since commit %s; the flights that let go of an object (Task 1, "
               "Table IV, the demo and the tracking plot) of an earlier commit held the payload for the grasp "
               "detector's 0.5 s after the release. At the let-go the cup rises 3 cm off the object, and a "
               "release not confirmed within 1.5 s aborts clear of the table, since commit %s (README.md); the "
               "flights that let go of an object (Task 1, Table IV, the IAGS forms' and the MAVLink path's "
               "Task 1, the faults, the soak, the demo, the tracking plot) of an earlier commit stayed on the "
               "object until the release was confirmed. The simulator flies with the effects a real vehicle feels "
               "(rotor and body drag, ground effect, a spread between the rotors, battery sag, IMU vibration, "
               "motion-capture latency, servo backlash; section \"Simulator fidelity effects\") since commit %s; "
               "flight results of an earlier commit, and the columns marked ideal, were flown without them.\n" % (
                   OPTIONS_ON_SINCE, UNLOAD_ON_SINCE, LIFT_SINCE, FIDELITY_ON_SINCE))


def presensing_section(out, results):
    """Pre-sensing: accuracy on the renders, the clutter scenes, the real frames and the latency."""
    pe = load(results, "presense_eval.json")
    out.append("## Pre-sensing (Sec. III-A)\n")
    if pe:
        out.append("| metric | ours | paper |\n|---|---:|---:|")
        out.append("| size accuracy, mean over the 8 objects (0.5-3 m, 3 yaws) | %.1f %% | " % (100 * pe["size_accuracy"])
                   + PAPER["size_accuracy"] + " |")
        out.append("| shape classification | %.1f %% | - |" % (100 * pe["shape_accuracy"]))
        out.append("| object-mass error, median (knowledge base) | %.1f %% | - |" % (100 * pe["mass_error_median"]))
        out.append("| segmentation + fit + prior, median per view | %.0f ms | - |\n" % pe["latency_ms_median"])
    else:
        out.append("not run\n")
    pc = load(results, "presense_clutter.json")
    if pc:
        out.append("Cluttered tabletop renders (`flyaware_presense_eval --scenes clutter`, %d views of 4-10 "
                   "objects, %d targets named by attribute prompts, each seen with at least 150 unoccluded pixels "
                   "(ray-cast); grounded: the box centre within the "
                   "target's footprint + 2 cm; size and shape on the grounded targets):\n" % (pc["views"], pc["targets"]))
        out.append("| scene type | targets | grounding | size accuracy | shape |\n|---|---:|---:|---:|---:|")
        for k, t in sorted(pc["per_scene_type"].items()) + [("**all**", pc)]:
            out.append("| %s | %d | %.1f %% | %.1f %% | %.1f %% |" % (k, t["targets"], 100 * t["grounding_accuracy"],
                                                                  100 * t["size_accuracy"], 100 * t["shape_accuracy"]))
        out.append("\nLatency median %.0f ms per target (issue targets: grounding 95 %%, size 93 %%).\n" % pc["latency_ms_median"])
        pl, rl = load(results, "presense_clutter_lccp.json"), load(results, "real_frames_lccp.json")
        if pl and rl:
            out.append("Instance segmentation, picked by measurement (`segmentation.lccp`):\n")
            out.append("| backend | renders: grounding | renders: size | renders: latency median | real frames grounded |")
            out.append("|---|---:|---:|---:|---:|")
            rf0 = load(results, "real_frames.json")
            for name, c, r in (("Euclidean clusters + colour split (default)", pc, rf0),
                               ("supervoxels + LCCP", pl, rl)):
                out.append("| %s | %.1f %% | %.1f %% | %.0f ms | %s |" % (
                    name, 100 * c["grounding_accuracy"], 100 * c["size_accuracy"], c["latency_ms_median"],
                    "%d of %d" % (r["grounded"], r["cases"]) if r else "-"))
            out.append("")
    rf = load(results, "real_frames.json")
    if rf:
        out.append("Real RealSense frames (`../shared/data/real_rgbd`, 5 cluttered tabletops, no gravity "
                   "given; `scripts/real_frames_eval.py`): **%d of %d** prompts grounded (the box centre "
                   "projects into the annotated object), %.0f %% of them with an everyday object's size "
                   "(1.5-45 cm), latency median %.0f ms per `scripts/flyaware presense` call (one process "
                   "each, first call).\n" % (rf["grounded"], rf["cases"], 100 * rf["plausible_size_share"],
                                             rf["latency_ms_median"]))
        out.append("| frame | prompt | grounded | label | size [m] |\n|---|---|---|---|---|")
        for c in rf["detail"]:
            size = " x ".join("%.3f" % v for v in sorted(c["size"], reverse=True)) if c.get("size") else "-"
            out.append("| %s | %s | %s | %s | %s |" % (c["frame"], c["prompt"], "yes" if c["grounded"] else "**no**",
                                                      c.get("label", c.get("reason", "")), size))
        out.append("")
    pb = os.path.join(results, "perception_bench.md")
    if os.path.exists(pb):
        out.append("Latency (Google Benchmark, 640x480, this machine):\n")
        out.append(open(pb).read())

def prior_section(out, results):
    """The knowledge-base prior against real products with published masses."""
    pp = load(results, "prior_products.json")
    out.append("## Physical prior on real products (Sec. III-A-3, offline knowledge base)\n")
    if not pp:
        out.append("not run\n")
        return
    out.append("`scripts/prior_products_eval.py`: `scripts/flyaware physical-prior` on the %d real products of "
               "`test/data/product_masses.csv` (published outer dimensions and gross masses, none of the paper's "
               "objects) and on the simulator's ten objects with their true sizes:\n" % pp["products"])
    out.append("| metric | ours | issue target |\n|---|---:|---:|")
    out.append("| products: median of mass error | %.1f %% | <= 25 %% |" % (100 * pp["mass_error_median"]))
    out.append("| products: 90th percentile of mass error | %.1f %% | <= 60 %% |" % (100 * pp["mass_error_p90"]))
    out.append("| products: true mass within +-2 sigma | %.1f %% | 85-98 %% |" % (100 * pp["within_2_sigma"]))
    out.append("| paper's objects: largest mass error | %.1f %% | <= 15 %% |" % (100 * pp["paper_objects_error_max"]))
    if pp.get("held_out"):
        out.append("| held out (%d products no source line cites): median of mass error | %.1f %% | - |"
                   % (pp["held_out"], 100 * pp["held_out_mass_error_median"]))
        out.append("| held out: true mass within +-2 sigma | %.1f %% | - |" % (100 * pp["held_out_within_2_sigma"]))
    out.append("")
    worst = sorted(pp["detail"], key=lambda r: -abs(r["error"]))[:5]
    out.append("Largest product errors: " + "; ".join("%s %+.0f %%" % (r["description"], 100 * r["error"])
                                                     for r in worst) + ".\n")


def split_section(out, results):
    """The final J_t error of single flights split into its parts (scripts/inertia_error_split.py)."""
    f = lambda v: " / ".join("%+.2f" % x for x in v)
    rows = []
    for obj in ("coffee_can", "cardboard_box"):
        for suffix, what in (("", "effects on"), ("_ideal", "ideal")):
            d = load(results, "inertia_split_%s%s.json" % (obj, suffix))
            if not d:
                continue
            pos, mass = d["object_position_m"], d["object_mass_kg"]
            rows.append("| %s, %s | %s | %s | %s | %s | %s | %s | %+.2f | %+.2f %% | %s |" % (
                obj.replace("_", " "), what, f(d["J_t_error_pct"]), f(d["parts_pct"]["object_height"]),
                f(d["parts_pct"]["object_lateral"]), f(d["parts_pct"]["object_mass"]),
                f(d["parts_pct"]["object_own_inertia"]), f(d["parts_pct"]["vehicle_and_arm_model"]),
                1000 * (pos["estimate"][2] - pos["truth"][2]),
                100 * (mass["estimate"] - mass["truth"]) / mass["truth"], d.get("commit", "-")))
    if rows:
        out.append("Where the final J_t error comes from (`scripts/inertia_error_split.py` on the flight's bag, at the "
                   "end of its hover): the loaded system as two bodies, the vehicle with its arm and the object, "
                   "from the simulator's truth; each part of the estimate put in alone. Per body axis, roll / pitch / "
                   "yaw, in % of the true J_t's diagonal; object held higher: the estimate's object CoM above the "
                   "simulator's [mm]; object mass: m^_o against the true m_o.\n")
        out.append("| flight | J_t error | object height | object lateral | object mass | object's own inertia | "
                   "vehicle and arm model | object held higher [mm] | object mass | commit |\n"
                   "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
        out.extend(rows)
        out.append("")


def table3_section(out, results):
    """Table III: the inertia estimate of the grasp mission, and the adaptation alone."""
    inertia = load(results, "inertia.json")
    out.append("## Table III: inertial parameter estimation (coffee can, 219 g)\n")
    if inertia:
        r = inertia["per_object"]["coffee_can"] if "per_object" in inertia else inertia
        out.append("| | m_t | c_t x | c_t y | c_t z | J_t 1 | J_t 2 | J_t 3 |\n|---|---:|---:|---:|---:|---:|---:|---:|")
        for stage, label in (("presensing", "pre-sensing"), ("final", "final")):
            p, o = PAPER["table3"][stage], r[stage]
            out.append("| paper, %s | %s | %s | %s | %s | %s | %s | %s |" % ((label, pct(p["mass"])) + tuple(pct(v) for v in p["com"]) + tuple(pct(v) for v in p["inertia"])))
            out.append("| ours, %s | %s | %s | %s | %s | %s | %s | %s |" % ((label, pct(o["mass"])) + tuple(pct(v) for v in o["com"]) + tuple(pct(v) for v in o["inertia"])))
        out.append("\nCoM errors relative to |c_t z| as the paper does (ours: %.2f mm final). Converged "
                   "(mass 4 %%, MoI 20 %%, CoM 2 mm) %.2f s after the suction cup touched, %.2f s after "
                   "lift-off; estimate ready %.1f s after start.\n" % (
                       1000 * r["final"]["com_error_m"], r["convergence_s"], r.get("convergence_after_liftoff_s", float("nan")),
                       r["estimate_ready_s"]))
        if "per_object" in inertia:
            out.append("All eight objects: final |m_t| error max %.3f %%, |J_t| error max %.3f %%, CoM error max %.2f mm, "
                       "convergence max %.2f s after contact.\n" % (100 * inertia["final_mass_abs_max"], 100 * inertia["final_inertia_abs_max"],
                                                                1000 * inertia["final_com_error_m_max"], inertia["convergence_s_max"]))
        i = load(results, "inertia_ideal.json")
        if i and "per_object" in i:
            out.append("With the simulator's fidelity effects on (above); ideal, the same flights with them off: final |m_t| "
                       "error max %.3f %%, |J_t| error max %.3f %%, CoM error max %.2f mm, convergence max %.2f s after "
                       "contact.\n" % (100 * i["final_mass_abs_max"], 100 * i["final_inertia_abs_max"],
                                       1000 * i["final_com_error_m_max"], i["convergence_s_max"]))
        for name, what in (("inertia_offcentre.json", "effects on"), ("inertia_offcentre_ideal.json", "ideal")):
            o = load(results, name)
            if o:
                r = o["per_object"]["coffee_can"] if "per_object" in o else o
                out.append("The coffee can grasped 2 cm off the top's centre (`inertia --object coffee_can --grasp-offset 0.02,0`, %s): "
                           "final |m_t| error %.3f %%, |J_t| error max %.3f %%, CoM error %.2f mm, converged %.2f s after contact.\n" % (
                               what, 100 * abs(r["final"]["mass"]),
                               100 * max(abs(v) for v in r["final"]["inertia"]),
                               1000 * r["final"]["com_error_m"], r["convergence_s"]))
        alone = []
        for effect in FIDELITY_EFFECTS:
            o = load(results, "inertia_only_%s.json" % effect)
            if o:
                r = o["per_object"]["coffee_can"] if "per_object" in o else o
                alone.append("%s: |J_t| %.3f %%, |m_t| %.3f %%, %.2f s" % (
                    effect, 100 * max(abs(v) for v in r["final"]["inertia"]), 100 * abs(r["final"]["mass"]),
                    r["convergence_s"]))
        if alone:
            out.append("Each effect alone, the coffee can centred (`inertia --object coffee_can --launch-arg "
                       "fidelity:=only:EFFECT`): final |J_t| error max, |m_t| error, convergence after contact: "
                       + "; ".join(alone) + ".\n")
        split_section(out, results)
    else:
        out.append("not run\n")
    adaptation = load(results, "adaptation.json")
    if adaptation and "final_mass_abs_mean" in adaptation:  # (a run of all eight)
        out.append("Post-grasp adaptation alone (`scripts/experiment adaptation`: each of the eight objects held "
                   "from t = 0, the prior's mass %+.0f %% off): final |m_t| error mean %.2f %%, |J_t| error max "
                   "%.2f %%, convergence max %.2f s.\n" % (
                       100 * adaptation.get("prior_error", float("nan")), 100 * adaptation["final_mass_abs_mean"],
                       100 * adaptation["final_inertia_abs_max"], adaptation["convergence_s_max"]))

# The simulator's fidelity effects, as sim.yaml names them (fidelity:=only:NAME).
FIDELITY_EFFECTS = ("rotor_drag", "body_drag", "ground_effect", "rotor_spread", "battery_sag", "imu_vibration",
                    "mocap_latency", "servo_play")


def ideal(results, name):
    """The same experiment flown in the ideal simulator (--launch-arg fidelity:=false), written
    beside it as NAME_ideal.json; None when not run."""
    return load(results, name.replace(".json", "_ideal.json"))


def fidelity_of(run):
    """'ideal' for a run with the simulator's fidelity effects off, else 'effects on'."""
    return "ideal" if run and run.get("launch_args", {}).get("fidelity") == "false" else "effects on"


CONTROLLER_LABELS = (("px4", "PX4 v1.14 (rate PID)"), ("l1", "L1Quad"), ("dob", "DOB"),
                     ("iags", "IAGS (ours)"), ("iags_dob", "IAGS + DOB (ours)"))


def gains_line(runs, keys, paper, what):
    """IAGS and IAGS + DOB against PX4 on each metric, beside the paper's gain; runs maps a
    controller to its result (the metric values at its top level)."""
    px4 = runs.get("px4")
    if not px4:
        return ""
    parts = []
    for c, label in (("iags", "IAGS"), ("iags_dob", "IAGS + DOB")):
        r = runs.get(c)
        if not r:
            continue
        cells = []
        for k, name in keys:
            if px4.get(k):
                g = r[k] / px4[k] - 1.0
                mark = "beats" if g < paper[k] else "short of"
                cells.append("%s %+.1f %% (%s the paper's %+.1f %%)" % (name, 100 * g, mark, 100 * paper[k]))
        parts.append("%s: %s" % (label, ", ".join(cells)))
    return "%s against PX4: %s.\n" % (what, "; ".join(parts)) if parts else ""


def best_line(runs, keys):
    """Which controller has the lowest value of each metric."""
    cells = []
    for k, name in keys:
        have = [(r[k], c) for c, r in runs.items() if r and r.get(k) is not None]
        if have:
            v, c = min(have)
            cells.append("%s: %s (%.4f)" % (name, dict(CONTROLLER_LABELS).get(c, c), v))
    return "Best with the effects on, per metric: %s.\n" % "; ".join(cells) if cells else ""


def table2_section(out, results):
    """Table II: hover with the arm moving, per controller, with the fidelity effects on and in
    the ideal simulator."""
    out.append("## Table II: hover with arm motion\n")
    rows = []
    runs, ideals = {}, {}
    for c, label in CONTROLLER_LABELS:
        h = load(results, "hover_%s.json" % c)
        i = ideal(results, "hover_%s.json" % c)
        if h:
            runs[c] = h
            ideals[c] = i
            p = PAPER["table2"].get(c)
            rows.append("| %s | %.4f | %.4f | %.4f | %.4f | %s | %s | %s |" % (
                label, h["pos_rmse_m"], h["pos_max_m"], h["roll_rmse_rad"], h["roll_max_rad"],
                "%.4f / %.4f" % (i["pos_rmse_m"], i["roll_rmse_rad"]) if i else "-",
                "%.3f / %.3f / %.3f / %.3f" % p if p else "-", h["commit"]))
    keys = (("pos_rmse_m", "pos RMSE"), ("roll_rmse_rad", "roll RMSE"))
    after = ""
    if runs:
        after = ("\nColumns 2-5: %s (the simulator's fidelity effects); ideal: the same flights with "
                 "them off (`--launch-arg fidelity:=false`).\n\n" % fidelity_of(next(iter(runs.values()))) +
                 best_line(runs, keys + (("pos_max_m", "pos max"), ("roll_max_rad", "roll max"))) + "\n" +
                 gains_line(runs, keys, PAPER["gains"]["table2"], "With the effects on") +
                 ("\n" + gains_line({c: i for c, i in ideals.items() if i}, keys, PAPER["gains"]["table2"], "Ideal")
                  if any(ideals.values()) else ""))
    table(out, "| controller | pos RMSE [m] | pos max [m] | roll RMSE [rad] | roll max [rad] | ideal: pos / roll RMSE | paper (pos RMSE / max / roll RMSE / max) | commit |\n"
               "|---|---:|---:|---:|---:|---:|---|---|", rows, after)

def task1_section(out, results):
    """Task 1: pick and place, PX4 against IAGS, overall and per object."""
    out.append("## Task 1: pick and place\n")
    runs = {c: load(results, "pick_place_%s.json" % c) for c in ("px4", "iags", "iags_dob")}
    ideals = {c: ideal(results, "pick_place_%s.json" % c) for c in runs}
    rows = []
    for c, t in runs.items():
        if t:
            done = [x for o in t["per_object"].values() for x in o["trials"] if x.get("success")]
            mean = lambda k: sum(x[k] for x in done) / len(done) if done and all(k in x for x in done) else float("nan")
            i = ideals[c]
            rows.append("| %s | %d | %.1f %% | %.4f | %.4f | %.4f | %.4f | %.4f | %s | %s |" % (
                c, t["trials_total"], 100 * t["success_rate"], t["pos_rmse_m_mean"], t["pos_rmse_m_std"],
                mean("pos_max_m"), mean("att_rmse_rad"), mean("att_max_rad"),
                "%.4f / %.4f (%d)" % (i["pos_rmse_m_mean"], i["pos_rmse_m_std"], i["trials_total"]) if i else "-",
                t["commit"]))
    task1_keys = (("pos_rmse_m_mean", "RMSE mean"), ("pos_rmse_m_std", "std"))
    present = {c: t for c, t in runs.items() if t}
    task1_gains = ""
    if present:
        task1_gains = ("\nThe columns before ideal: %s (the simulator's fidelity effects); ideal: the same trials with them off.\n\n" % fidelity_of(next(iter(present.values()))) +
                       best_line(present, task1_keys) + "\n" +
                       gains_line(present, task1_keys, PAPER["gains"]["task1"], "With the effects on") +
                       ("\n" + gains_line({c: i for c, i in ideals.items() if i}, task1_keys, PAPER["gains"]["task1"], "Ideal")
                        if any(ideals.values()) else ""))
    merged = ["%s: runs over seed ranges starting at %s joined with scripts/merge_trials.py (the same seed gives the same trial)" % (
        c, ", ".join(str(x) for x in sorted(set(t["merged_from"])))) for c, t in runs.items()
        if t and t.get("merged_from")]
    table(out, "| controller | trials | success | pos RMSE mean [m] | std [m] | pos max [m] | att RMSE [rad] | att max [rad] | ideal: RMSE mean / std (trials) | commit |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|", rows,
          "\nPaper: IAGS reduces the RMSE mean by %s and its std by %s against PX4. pos max, att RMSE and "
          % (PAPER["task1_rmse_mean_gain"], PAPER["task1_rmse_std_gain"]) +
          "att max: means over the placed trials.\n" + task1_gains + task1_ours(runs["px4"], runs["iags"]) +
          "".join("\n%s.\n" % m for m in merged))
    cs = [c for c in ("px4", "iags", "iags_dob") if runs[c]]
    if runs["px4"] and runs["iags"]:
        rows = []
        for name in runs["iags"]["per_object"]:
            cells = []
            for c in cs:
                o = runs[c]["per_object"].get(name)
                cells.append("%d/%d" % (sum(1 for t in o["trials"] if t.get("success")), len(o["trials"])) if o else "-")
            for c in cs:
                o = runs[c]["per_object"].get(name)
                cells.append("%.4f" % o["pos_rmse_m"] if o else "-")
            rows.append("| %s | %s |" % (name, " | ".join(cells)))
        table(out, "| object | %s | %s |\n|---|%s" % (" | ".join("%s placed" % c for c in cs), " | ".join("%s pos RMSE [m]" % c for c in cs),
                                                      "---:|" * (2 * len(cs))), rows,
              "\nFailed trials and their reasons are in pick_place_*.json (per_object.*.trials).\n")

def task2_section(out, results):
    """Task 2: the gate in lateral wind."""
    out.append("## Task 2: gate with lateral wind\n")
    rows = []
    runs, ideals = {}, {}
    for c in ("px4", "iags", "iags_dob"):
        g = load(results, "gate_wind_%s.json" % c)
        i = ideal(results, "gate_wind_%s.json" % c)
        if g:
            runs[c], ideals[c] = g, i
            loop = lambda r: "%.4f" % r["rate_loop_rmse_rad_s"] if r and "rate_loop_rmse_rad_s" in r else "-"
            rows.append("| %s | %.4f | %.4f | %.4f | %.4f | %s | %s | %.1f | %s | %s | %s |" % (
                c, g["pos_rmse_m"], g["vel_rmse_m_s"], g["att_rmse_rad"], g["rate_rmse_rad_s"], loop(g), g["passed_gate"],
                100 * g["gate_clearance_m"], ", ".join(g.get("gate_contacts", [])) or "none",
                "%.4f / %.4f / %.4f / %.4f / %s" % (i["pos_rmse_m"], i["vel_rmse_m_s"], i["att_rmse_rad"], i["rate_rmse_rad_s"], loop(i))
                if i else "-", g["commit"]))
    keys = (("pos_rmse_m", "pos"), ("vel_rmse_m_s", "vel"), ("att_rmse_rad", "att"), ("rate_rmse_rad_s", "rate"),
            ("rate_loop_rmse_rad_s", "rate loop"))
    gains = ""
    if runs:
        gains = ("\nThe columns before ideal: %s (the simulator's fidelity effects); ideal: pos / vel / att / rate / rate-loop RMSE of the same flight with them off.\n\n" % fidelity_of(next(iter(runs.values()))) +
                 best_line(runs, keys) + "\n" + gains_line(runs, keys, PAPER["gains"]["task2"], "With the effects on") +
                 ("\n" + gains_line({c: i for c, i in ideals.items() if i}, keys, PAPER["gains"]["task2"], "Ideal")
                  if any(ideals.values()) else ""))
    table(out, "| controller | pos RMSE [m] | vel RMSE [m/s] | att RMSE [rad] | rate RMSE [rad/s] | rate-loop RMSE [rad/s] | passed | clearance [cm] | gate contacts | ideal: pos / vel / att / rate / rate loop | commit |\n|---|---:|---:|---:|---:|---:|---|---:|---|---:|---|", rows,
          gains + "\nrate RMSE is against the attitude target's feed-forward rates; rate-loop RMSE against the rate loop's own "
          "setpoint omega^des (rate_controller/status), the rate error its PID (Eq. 10) acts on: the attitude loop's "
          "correction is in the setpoint, so not in this error. "
          "passed: crossed with no contact between the gate and the vehicle, arm or held object (the simulator's contacts) "
          "and a positive clearance of the rotor discs, legs and object to the opening.\n")

def table4_section(out, results):
    """Table IV: the ablation, and Pre + DOBm against the Baseline trial by trial."""
    out.append("## Table IV: ablation\n")
    paper4 = PAPER["table4"]
    rows = []
    for b in ("px4", "dob"):
        for v in ("pre+dobm", "pre", "dobm", "baseline"):
            a = load(results, "ablation_%s_%s.json" % (b, v))
            i = ideal(results, "ablation_%s_%s.json" % (b, v))
            if a:
                m = a.get("moving")
                rows.append("| %s | %s | %.4f | %.4f | %.4f | %.4f | %s | %d | %.0f %% | %s | %s | %s | %s |" % (
                    b, v, a["pos_rmse_m"], a["pos_max_m"], a["att_rmse_rad"], a["att_max_rad"],
                    "%.4f / %.4f (%.0f)" % (m["pos_rmse_m"], m["att_rmse_rad"], m["samples"]) if m else "n/a",
                    len(a["trials"]), 100 * a["success_rate"], a.get("controller", "-"),
                    "%.4f / %.4f" % (i["pos_rmse_m"], i["att_rmse_rad"]) if i else "-", paper4[(b, v)], a["commit"]))
    table(out, "| base | variant | pos RMSE [m] | pos max [m] | att RMSE [rad] | att max [rad] | equal windows: pos / att RMSE (samples) | trials | placed | controller | ideal: pos / att RMSE | paper (same columns) | commit |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---|---|", rows,
          "\nWith the simulator's fidelity effects on; ideal: the same trials with them off. The dob base's Pre, DOBm and Pre + DOBm fly IAGS + DOB (controller).\n\n"
          "Baseline: no prior, no DOBm mass; the position loop's mass from the PX4-style hover-thrust estimator. "
          "The RMSE columns cover the whole flight, so a variant that takes longer to arrive within the mission's "
          "tolerances also counts more calm hover; the equal-windows column takes the errors only while the reference "
          "moves and for 1 s after each segment, windows of the same length in every variant (samples at 100 Hz, "
          "mean per trial).\n")
    paired = [paired_line(b, load(results, "ablation_%s_pre+dobm.json" % b), load(results, "ablation_%s_baseline.json" % b))
              for b in ("px4", "dob")]
    if any(paired):
        out.append("Pre + DOBm against the Baseline, trial by trial (the same object and seed): in how many trials "
                   "Pre + DOBm has the lower error, and the mean flight duration of each.\n")
        out.extend(line for line in paired if line)
        out.append("")

def iags_forms_section(out, results):
    """The paper's Eq. (11) against PX4's MC_*RATE_K form of K_k, the same flights."""
    runs = {(exp, form): load(results, "iags_form_%s_%s.json" % (exp, form))
            for exp in ("hover", "gate_wind", "pick_place") for form in ("paper", "px4_param")}
    if not any(runs.values()):
        return
    out.append("## IAGS forms: Eq. (11) against PX4's MC_*RATE_K\n")
    out.append("IAGS with K_k applied as the paper's Eq. (11) (the whole PID, stored integral included) and as PX4 "
               "v1.14 applies `MC_*RATE_K` (`rate.iags_form: px4_param`: the P, I and D gains, the limit on the "
               "scaled integral), the same seeds (`scripts/experiment ... --launch-arg iags_form:=FORM`). Table II "
               "and Task 2 hold the object from the start, so K_k is constant and the two forms differ only where "
               "the integral meets its limit; Task 1 (the coffee can, seeds 1-2) has the K_k step at the grasp.\n")
    metrics = (("hover", "Table II", (("pos_rmse_m", "position RMSE [m]"), ("roll_rmse_rad", "roll RMSE [rad]"))),
               ("gate_wind", "Task 2", (("pos_rmse_m", "position RMSE [m]"), ("vel_rmse_m_s", "velocity RMSE [m/s]"),
                                        ("att_rmse_rad", "attitude RMSE [rad]"), ("rate_rmse_rad_s", "rate RMSE [rad/s]"))),
               ("pick_place", "Task 1", (("pos_rmse_m_mean", "position RMSE, mean [m]"),)))
    rows = []
    for exp, name, keys in metrics:
        a, b = runs[(exp, "paper")], runs[(exp, "px4_param")]
        if not (a and b):
            continue
        for key, label in keys:
            rows.append("| %s | %s | %.5f | %.5f | %+.2f %% |" % (name, label, a[key], b[key], 100.0 * (b[key] / a[key] - 1.0)))
    commits = sorted({r["commit"] for r in runs.values() if r})
    table(out, "| | | paper (Eq. 11) | px4_param | px4_param vs paper |\n|---|---|---:|---:|---:|", rows,
          "\nMeasured at commit %s.\n" % ", ".join(commits))


def mavlink_path_section(out, results):
    """Table II and a Task 1 trial through px4_bridge and px4_sitl beside the direct path."""
    runs = {(exp, path, c): load(results, "mavlink_path_%s_%s_%s.json" % (exp, path, c))
            for exp in ("hover", "pick_place") for path in ("direct", "px4") for c in ("px4", "iags")}
    if not any(runs.values()):
        return
    out.append("## The MAVLink path: through px4_bridge and a PX4 stand-in\n")
    out.append("The same flights on the direct path (rate_controller) and through the MAVLink path "
               "(`scripts/experiment ... --px4`: px4_bridge over UDP to px4_sitl, which flies PX4 v1.14's rate loop with "
               "its dt, NaN, derivative and start-up handling and K = MC_*RATE_K written by the bridge from K_k; "
               "README, On the vehicle). The bridge sends body rates from its attitude loop (`setpoint_mode: rates`). "
               "Table II: all nine objects, seed 1; Task 1: one trial on the coffee can, seed 1.\n")
    rows = []
    for c in ("px4", "iags"):
        a, b = runs[("hover", "direct", c)], runs[("hover", "px4", c)]
        if a and b:
            for key, label in (("pos_rmse_m", "position RMSE [m]"), ("roll_rmse_rad", "roll RMSE [rad]")):
                rows.append("| Table II | %s | %s | %.5f | %.5f | %+.2f %% |" % (
                    c.upper() if c == "px4" else "IAGS", label, a[key], b[key], 100.0 * (b[key] / a[key] - 1.0)))
    trial = lambda r: r["per_object"]["coffee_can"]["trials"][0] if r else None
    delays = []
    for c in ("px4", "iags"):
        a, b = trial(runs[("pick_place", "direct", c)]), trial(runs[("pick_place", "px4", c)])
        if a and b:
            for key, label in (("pos_rmse_m", "position RMSE [m]"), ("att_rmse_rad", "attitude RMSE [rad]")):
                rows.append("| Task 1 | %s | %s | %.5f | %.5f | %+.2f %% |" % (
                    c.upper() if c == "px4" else "IAGS", label, a[key], b[key], 100.0 * (b[key] / a[key] - 1.0)))
            rows.append("| Task 1 | %s | placed | %s | %s | |" % (c.upper() if c == "px4" else "IAGS", a["success"], b["success"]))
            if c == "iags" and b.get("px4_gain_delay"):  # (the PX4 baseline writes no gains)
                delays.append(b["px4_gain_delay"])
    commits = sorted({r["commit"] for r in runs.values() if r})
    table(out, "| | controller | | direct | MAVLink | MAVLink vs direct |\n|---|---|---|---:|---:|---:|", rows, "")
    for d in delays:
        out.append("From a K_k change to PX4 flying it (IAGS, Task 1; `px4_gain_delay`): %s of sim time for roll, "
                   "pitch and yaw (nan: that K_k never moved by the bridge's 2 %% threshold); %d MC_*RATE_K changes "
                   "flown in the flight. The writes go at the bridge's wall-clock pace while the lockstep waits only "
                   "for the setpoints, so the delay varies from run to run by a few ticks.\n" % (
                       ", ".join("%.3f s" % x for x in d["delay_s"]), d["changes_flown"]))
    out.append("Measured at commit %s.\n" % ", ".join(commits))


def simulator_section(out, results):
    """The simulator's real-time factor and render cost, and its fidelity effects."""
    sb = load(results, "sim_bench.json")
    check = load(results, "sim_check.json")
    if check and check.get("fidelity"):
        out.append("## Simulator fidelity effects\n")
        out.append("The effects the flight results above fly with (`scripts/experiment sim-check`, `fidelity`; values and "
                   "sources in config/sim.yaml):\n")
        out.extend("- %s" % e for e in check["fidelity"])
        out.append("")
    if sb:
        out.append("## Simulator (this machine)\n")
        out.append("Medians of %d runs of %.0f s of hover in process, 1 kHz physics (`flyaware_sim_bench`): real-time factor "
                   "%.2f with the 30 Hz 640x480 RGB-D camera rendering headless (%.2f ms per frame), %.2f without it (the baseline of the same run; "
                   "ratio %.2f); physics %.1f us per step.\n" % (
                       sb["repetitions"], sb["sim_seconds"], sb["rtf"], sb["render_ms_per_frame"],
                       sb["baseline_rtf_camera_off"], sb["rtf_ratio_to_baseline"], sb["physics_us_per_step"]))

def plots_section(out, results):
    """The plots make bench wrote."""
    plots = [(f, d) for f, d in (("tracking_controllers.png", "tracking error per controller, the same pick-and-place mission"),
                                 ("demo_inertia.png", "inertia estimate over time against the truth (make demo)"),
                                 ("demo_tracking.png", "tracking error of the demo mission"),
                                 ("bode.png", "Bode plot of the rate loop with its margins (the mu-critical case per axis)"))
             if os.path.exists(os.path.join(results, f))]
    if plots:
        out.append("## Plots\n")
        out.extend("- `%s`: %s" % p for p in plots)
        out.append("")

def core_section(out, results):
    """The core's micro-benchmarks."""
    core = os.path.join(results, "core_bench.md")
    if os.path.exists(core):
        out.append("## Core micro-benchmarks\n")
        out.append(open(core).read())


def main(results, keep=False):
    out = []
    header(out, results)
    presensing_section(out, results)
    prior_section(out, results)
    table3_section(out, results)
    robustness(out, load(results, "margins.json"), load(results, "sysid.json"))
    table2_section(out, results)
    task1_section(out, results)
    task2_section(out, results)
    table4_section(out, results)
    iags_forms_section(out, results)
    mavlink_path_section(out, results)
    simulator_section(out, results)
    latency(out, results)
    sweeps(out, results)
    reliability(out, results)
    soak_section(out, results)
    faults_section(out, results)
    plots_section(out, results)
    core_section(out, results)
    text = "\n".join(out) + "\n"
    path = os.path.join(results, "RESULTS.md")
    if keep and os.path.exists(path):
        text = keep_missing(text, open(path).read(), os.listdir(results))
    open(path, "w").write(text)


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--keep"]
    main(args[0] if args else os.path.join(os.path.dirname(__file__), "..", "results"), keep="--keep" in sys.argv[1:])
