#!/usr/bin/env python3
"""Side-by-side CPU times of two builds of one Google Benchmark binary (old, new).

Runs the two binaries alternately (the order swapped every round), ROUNDS times each, so
both see the same machine load, and prints per benchmark the median (or minimum) CPU time
of each and the ratio old/new (> 1: new is faster). CPU time, not wall time: on a loaded
machine wall time mostly measures the others.

  scripts/bench_compare.py OLD_BINARY NEW_BINARY [--rounds 3] [--stat median|min]
                           [--cpu N] [-- benchmark args...]

--cpu N runs both on CPU N only. On this VM kind the two vCPUs need not be equal: on
2026-12-20 one of them at a time ran the RK4 step 1.5-1.7x slower than the other,
whichever binary it was given (which one changed within the hour), so an unpinned run
measured where the scheduler put each binary, not the binary. Check both CPUs first.

Example (old = a build of the base commit in another worktree):
  scripts/bench_compare.py /tmp/old/tailsim_simulator_bench \\
      build/release/bench/tailsim_simulator_bench -- --benchmark_filter='Rk4|Replay'
"""
import argparse
import json
import os
import statistics
import subprocess
import sys


def run(binary, extra):
    out = subprocess.run([binary, "--benchmark_format=json", *extra], check=True,
                         capture_output=True, text=True).stdout
    return {b["name"]: (b["cpu_time"], b["time_unit"]) for b in json.loads(out)["benchmarks"]
            if b.get("run_type", "iteration") == "iteration"}


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    p = argparse.ArgumentParser()
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--stat", choices=("median", "min"), default="median",
                   help="min: the fastest round of each, for a VM whose speed jumps between "
                        "modes (the slow rounds measure the neighbours)")
    p.add_argument("--cpu", type=int, help="pin both binaries to this CPU")
    a = p.parse_args(argv)
    if a.cpu is not None:
        os.sched_setaffinity(0, {a.cpu})  # the benchmark processes inherit it
    times = {"old": {}, "new": {}}
    pair = (("old", a.old), ("new", a.new))
    for r in range(a.rounds):
        # ABBA: the binary run second in a round can be systematically slower (seen on
        # this VM), so the order alternates.
        for key, binary in (pair if r % 2 == 0 else pair[::-1]):
            for name, (t, unit) in run(binary, extra).items():
                times[key].setdefault(name, []).append((t, unit))
    print(f"{'benchmark':40s} {'old CPU':>14s} {'new CPU':>14s} {'old/new':>8s}")
    for name, olds in times["old"].items():
        news = times["new"].get(name)
        if not news:
            continue
        unit = olds[0][1]
        stat = min if a.stat == "min" else statistics.median
        o = stat(t for t, _ in olds)
        n = stat(t for t, _ in news)
        print(f"{name:40s} {o:11.4g} {unit:2s} {n:11.4g} {unit:2s} {o / n:8.2f}")


if __name__ == "__main__":
    main()
