"""The project and its NumPy peer side by side, in one run, on one scenario (README.md).

    python benches/peer/compare.py [--scenario fixtures/rigid60/scenario.json]
        [--squeal target/release/squeal] [--threads 2] [--repeat 7]

Steps: the per-case inputs are exported (`peer_inputs` example; not timed); then
`squeal sweep SCENARIO --threads T --no-figures` and the peer (`loop_peer.py`, T processes)
run alternately, project first and last, each timed by its wall clock; the uptime load
average is printed before and after. Last, the crossings are compared: for every crossing
the project reports, whether the peer has one of the same sense within 2 Hz (its grid is
1 Hz and it interpolates linearly), and the squealing cases of both.

Seven runs of the project by default: its sweep takes about 0.3 s, and on a shared host the
same deterministic work has taken from 0.6 to 1.0 s of CPU in consecutive runs, so the
median of three short runs moved the ratio by ±25 %; each of the peer's 25 s runs averages
that out by itself (docs/performance.md, "After the merge of 2026-12-24").
"""

import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def load_average():
    with open("/proc/loadavg") as fh:
        return " ".join(fh.read().split()[:3])


def timed(cmd, env=None):
    """Wall time and CPU time (user + system of the process and its children), s."""
    before = os.times()
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    wall = time.perf_counter() - start
    after = os.times()
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    return wall, cpu


def without_closed_loop(scenario, work):
    """A copy of the scenario with `analysis.closed_loop` false (no dense state-space
    eigensolve per case; the crossings' Newton poles stay) and the wheel path absolute."""
    with open(scenario) as fh:
        doc = json.load(fh)
    model = doc["wheel"]["modal_model"]
    if isinstance(model, str):
        doc["wheel"]["modal_model"] = os.path.join(os.path.dirname(os.path.abspath(scenario)), model)
    doc.setdefault("analysis", {})["closed_loop"] = False
    path = os.path.join(work, "scenario-no-closed-loop.json")
    with open(path, "w") as fh:
        json.dump(doc, fh)
    return path


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=os.path.join(ROOT, "fixtures/rigid60/scenario.json"))
    p.add_argument("--squeal", default=os.path.join(ROOT, "target/release/squeal"))
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--repeat", type=int, default=7, help="runs of the project (the peer runs repeat - 1 times, at least once)")
    p.add_argument("--no-closed-loop", action="store_true", help="run the project with analysis.closed_loop false")
    a = p.parse_args()
    work = tempfile.mkdtemp(prefix="squeal-peer-")
    if a.no_closed_loop:
        a.scenario = without_closed_loop(a.scenario, work)
    inputs = os.path.join(work, "inputs.json")
    subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "squeal-loop", "--example", "peer_inputs", "--", a.scenario, inputs],
        check=True,
        cwd=ROOT,
    )
    out_dir = os.path.join(work, "sweep")
    peer_out = os.path.join(work, "peer.json")
    project_cmd = [a.squeal, "sweep", a.scenario, "--out", out_dir, "--no-figures", "--threads", str(a.threads)]
    peer_cmd = [sys.executable, os.path.join(HERE, "loop_peer.py"), inputs, peer_out, "--processes", str(a.threads)]
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    print(f"load average before: {load_average()}")
    project, peer, peer_loop = [], [], []
    for r in range(a.repeat):
        project.append(timed(project_cmd))
        if r < max(1, a.repeat - 1):
            peer.append(timed(peer_cmd, env))
            with open(peer_out) as fh:
                peer_loop.append(json.load(fh)["wall_s"])
    print(f"load average after:  {load_average()}")
    med = statistics.median
    pw, pc = [w for w, _ in project], [c for _, c in project]
    qw, qc = [w for w, _ in peer], [c for _, c in peer]
    print(f"project  `squeal sweep` ({a.threads} threads): wall " + ", ".join(f"{t:.2f}" for t in pw) + f" s (median {med(pw):.2f}); CPU " + ", ".join(f"{t:.2f}" for t in pc) + " s")
    print(f"peer     loop_peer.py ({a.threads} processes): wall " + ", ".join(f"{t:.1f}" for t in qw) + f" s (median {med(qw):.1f}); its loop alone " + ", ".join(f"{t:.1f}" for t in peer_loop) + " s; CPU " + ", ".join(f"{t:.1f}" for t in qc) + " s")
    print(f"ratio, wall (peer loop alone / whole project command, medians): {med(peer_loop) / med(pw):.1f}x")
    print(f"ratio, wall (peer command / project command, medians): {med(qw) / med(pw):.1f}x")
    print(f"ratio, CPU (peer command / project command, medians): {med(qc) / med(pc):.1f}x")
    agreement(os.path.join(out_dir, "unstable.csv"), peer_out)


def agreement(unstable_csv, peer_json):
    with open(unstable_csv) as fh:
        ours = list(csv.DictReader(fh))
    with open(peer_json) as fh:
        theirs = {c["index"]: c.get("crossings", []) for c in json.load(fh)["cases"]}
    found = 0
    for row in ours:
        f, sense = float(row["frequency_hz"]), int(row["sense"])
        if any(abs(f - g) <= 2.0 and s == sense for g, _, s in theirs.get(int(row["case"]), [])):
            found += 1
    n_peer = sum(len(v) for v in theirs.values())
    ours_cases = {int(r["case"]) for r in ours}
    peer_cases = {k for k, v in theirs.items() if v}
    print(
        f"crossings: project {len(ours)}, peer {n_peer}; of the project's, {found} "
        f"({100.0 * found / max(1, len(ours)):.1f} %) have a peer crossing of the same sense within 2 Hz"
    )
    print(
        f"squealing cases: project {len(ours_cases)}, peer {len(peer_cases)}, "
        f"both {len(ours_cases & peer_cases)}"
    )


if __name__ == "__main__":
    main()
