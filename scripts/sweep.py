"""How scripts/experiment runs the launches of an experiment of several runs (a sweep).

An experiment lists its runs as specs, JSON objects that hold everything one run needs (the
launch file and its arguments, the time limit, the options of the command line that apply to
every run), and `execute` runs them one way or another; the results come back in the order of
the specs, so the experiment's summary is the same whichever way they ran:

- sequentially, in this process (the default);
- through GNU parallel (`--jobs N`, with `--sshloginfile F` passed on for other machines):
  each job is `scripts/experiment _run SPEC`, which prints the run's result as one JSON line;
- as a Slurm job array (`--slurm DIR`): DIR gets the specs, `array.sbatch` (one task per spec,
  each writing results/TASK.json), `merge.sbatch` (the experiment's summary from those files,
  written to DIR/result.json) and `submit.sh` (both, the merge after the array); nothing runs;
- from the results of such a directory (`scripts/experiment _merge DIR`).

A run is a ROS graph with its own master on a free port, and the simulator runs in lockstep, so a
run gives the same result whichever machine or core it runs on and whatever runs beside it."""
import json
import os
import shlex
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
EXPERIMENT = os.path.join(ROOT, "scripts", "experiment")
SPECS = "specs.jsonl"


class Options:
    """The sweep options of the command line: jobs (0 or 1: sequential), sshloginfile, slurm
    (a directory to write instead of running), merge (a directory to read the results from)."""

    def __init__(self, jobs=0, sshloginfile="", slurm="", merge="", commit="", argv=()):
        self.jobs, self.sshloginfile, self.slurm, self.merge = jobs, sshloginfile, slurm, merge
        self.commit = commit  # the commit the runs start from (kept for the Slurm merge step)
        self.argv = list(argv)  # the experiment's command line (the Slurm merge step parses it)


class SweepWritten(Exception):
    """--slurm: the job directory is written; the experiment stops before its summary."""

    def __init__(self, summary):
        super().__init__("sweep written")
        self.summary = summary


def fail(message, code=1):
    print("error: " + message, file=sys.stderr)
    sys.exit(code)


def execute(specs, run_one, options):
    """The results of `specs` in their order. run_one(spec) runs one in this process. The merge
    step of a Slurm sweep comes first: its command line still names --slurm."""
    if options.merge:
        return read_results(options.merge, specs)
    if options.slurm:
        raise SweepWritten(write_slurm(options.slurm, specs, options.argv, options.commit))
    if options.jobs > 1 or options.sshloginfile:
        return run_parallel(specs, options)
    return [run_one(s) for s in specs]


def spec_lines(specs):
    return "".join(json.dumps(s, sort_keys=True) + "\n" for s in specs)


def run_parallel(specs, options):
    """Each spec a GNU parallel job; their stdout in the order of the specs (--keep-order). A job
    that fails (an experiment error, not a failed trial: those are results) stops the sweep once
    the running jobs end (--halt soon,fail=1)."""
    import tempfile
    with tempfile.TemporaryDirectory(prefix="flyaware_sweep_") as tmp:
        path = os.path.join(tmp, SPECS)
        with open(path, "w") as f:
            f.write(spec_lines(specs))
        cmd = ["parallel", "--keep-order", "--halt", "soon,fail=1", "--jobs", str(max(options.jobs, 1))]
        if options.sshloginfile:
            # Other machines need the project and its build at the same path (ROOT).
            cmd += ["--sshloginfile", options.sshloginfile]
        cmd += [EXPERIMENT, "_run", "::::", path]
        try:
            proc = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)
        except FileNotFoundError:
            fail("--jobs needs GNU parallel (Debian's parallel; make setup installs it)", 2)
    if proc.returncode != 0:
        fail("a run of the sweep failed (parallel exit %d; its message is above)" % proc.returncode)
    results = [json.loads(line) for line in proc.stdout.splitlines() if line.strip()]
    if len(results) != len(specs):
        fail("parallel gave %d results for %d runs" % (len(results), len(specs)))
    return results


def write_slurm(directory, specs, argv, commit=""):
    """The job directory for `sbatch`; a summary of what was written (the command's output)."""
    directory = os.path.abspath(directory)
    os.makedirs(os.path.join(directory, "results"), exist_ok=True)
    os.makedirs(os.path.join(directory, "logs"), exist_ok=True)
    with open(os.path.join(directory, SPECS), "w") as f:
        f.write(spec_lines(specs))
    with open(os.path.join(directory, "sweep.json"), "w") as f:
        json.dump({"argv": argv, "runs": len(specs), "commit": commit}, f, indent=1)
    d = shlex.quote(directory)
    name = "flyaware-" + (argv[0] if argv else "sweep")
    array = """#!/bin/bash
# One task per run of the sweep: the run of line SLURM_ARRAY_TASK_ID + 1 of specs.jsonl, its
# result written to results/SLURM_ARRAY_TASK_ID.json. Each run starts its own ROS master.
#SBATCH --job-name={name}
#SBATCH --array=0-{last}
#SBATCH --cpus-per-task=2
#SBATCH --output={d}/logs/%A_%a.out
set -eo pipefail
task="${{SLURM_ARRAY_TASK_ID:?run as a Slurm array task}}"
spec="$(sed -n "$((task + 1))p" {d}/{specs})"
[[ -n "$spec" ]] || {{ echo "no run $task in {d}/{specs}" >&2; exit 2; }}
{exp} _run "$spec" > {d}/results/"$task".json.part
mv {d}/results/"$task".json.part {d}/results/"$task".json
""".format(name=name, last=len(specs) - 1, d=d, specs=SPECS, exp=shlex.quote(EXPERIMENT))
    merge = """#!/bin/bash
# The experiment's summary from results/*.json (every task of array.sbatch), as the same command
# run without --slurm prints it; written to result.json.
#SBATCH --job-name={name}-merge
#SBATCH --output={d}/logs/merge.out
set -eo pipefail
{exp} _merge {d} > {d}/result.json.part
mv {d}/result.json.part {d}/result.json
""".format(name=name, d=d, exp=shlex.quote(EXPERIMENT))
    submit = """#!/bin/bash
# Submits the array, then the merge to start once every task has succeeded.
set -eo pipefail
array=$(sbatch --parsable {d}/array.sbatch)
merge=$(sbatch --parsable --dependency=afterok:"${{array%%;*}}" {d}/merge.sbatch)
echo "array job $array, merge job $merge: the result will be {d}/result.json"
""".format(d=d)
    for file_name, text in (("array.sbatch", array), ("merge.sbatch", merge), ("submit.sh", submit)):
        path = os.path.join(directory, file_name)
        with open(path, "w") as f:
            f.write(text)
        os.chmod(path, 0o755)
    return {"slurm": directory, "runs": len(specs), "submit": os.path.join(directory, "submit.sh"),
            "result": os.path.join(directory, "result.json")}


def read_results(directory, specs):
    """The results of a Slurm job directory, checked to be the runs this command line makes."""
    with open(os.path.join(directory, SPECS)) as f:
        if f.read() != spec_lines(specs):
            fail("%s/%s does not hold the runs of this command line" % (directory, SPECS))
    results = []
    missing = []
    for k in range(len(specs)):
        path = os.path.join(directory, "results", "%d.json" % k)
        if not os.path.exists(path):
            missing.append(k)
            continue
        with open(path) as f:
            results.append(json.load(f))
    if missing:
        fail("%s: no result of run(s) %s (see %s/logs)" % (directory, ", ".join(map(str, missing)), directory))
    return results


def load_sweep(directory):
    """What --slurm wrote of its command line: {"argv", "runs", "commit"}."""
    path = os.path.join(directory, "sweep.json")
    try:
        with open(path) as f:
            meta = json.load(f)
        if not isinstance(meta.get("argv"), list):
            raise KeyError("argv")
        return meta
    except (OSError, ValueError, KeyError) as e:
        fail("%s: not a sweep written by --slurm (%s)" % (path, e), 2)

