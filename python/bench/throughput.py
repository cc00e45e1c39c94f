"""Python batch update vs the native Rust batch, in one process.

    python python/bench/throughput.py [--points 100000] [--rule bazant-oh:21] [--repeat 7]

Both update 1e5 points x 21 directions (bazant-oh:21) with the tangent, from
the same states to the same strains (Y = 1, H = 100: about 10 % of the
directions slide). In each repetition, alternating:
- native: mohr._native_benchmark, the rayon loop of Model::try_stress_tangent
  (the checked update the Python calls run) on Rust-owned data (State per
  point, Mandel vectors); also the unchecked Model::stress_tangent_batch;
- update_into: Model.update_into on NumPy arrays, the default (atomic): a
  first pass checks and bounds the inputs, then the caller's arrays are
  written directly (nothing written on error);
- atomic=False: Model.update_into writing the caller's arrays directly;
- update: Model.update, allocating its outputs (fresh pages).
Prints, per variant, the median and range of the wall time (points/s) and
the mean CPU time per run summed over the process's threads
(mohr._cpu_seconds, /proc/self/task/*/schedstat, the same clock for both;
robust to other processes on a shared machine), and each ratio to native
checked; then the ratios paired per repetition (each variant against the
native checked run of the same repetition), robust to a machine whose speed
drifts between repetitions. The native runs are timed inside Rust around the
update alone."""

import argparse
import os
import statistics
import time

# NumPy's OpenBLAS keeps worker threads that spin after a call; on a
# 2-core machine they took CPU from the update's threads (and counted in the
# process's CPU time): 127 ms against 86 ms CPU per run of the unchecked
# native update. Nothing here calls BLAS; one thread, before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import mohr  # noqa: E402


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--points", type=int, default=100_000)
    p.add_argument("--rule", default="bazant-oh:21")
    p.add_argument("--repeat", type=int, default=7)
    a = p.parse_args()
    model = mohr.Model.isotropic(dim=3, E=30000.0, nu=0.2, phi=30.0, Y=1.0, H=100.0, rule=a.rule)
    n, m = a.points, model.ntens
    eps = np.random.default_rng(0).uniform(-1e-3, 1e-3, (n, m))
    s0 = model.initial_state(n)
    so, sig, c = np.empty_like(s0), np.empty((n, m)), np.empty((n, m, m))
    branch = np.empty((n, model.ndir))
    model.update_into(eps, s0, np.empty_like(s0), np.empty((n, m)), branch=branch)
    sliding = (branch == 1).mean()
    model.update_into(eps, s0, so, sig, c)  # warm-up (and the scratch)
    wall = {k: [] for k in ("native checked", "native unchecked", "update_into", "atomic=False", "update")}
    cpu = {k: [] for k in wall}

    def native(checked):
        return mohr._native_benchmark(model, eps, s0, repeat=1, checked=checked)[0]

    def timed(f):
        t, w = mohr._cpu_seconds(), time.perf_counter()
        f()
        return time.perf_counter() - w, mohr._cpu_seconds() - t

    for _ in range(a.repeat):
        for k, f in (
            ("native checked", lambda: native(True)),
            ("update_into", lambda: timed(lambda: model.update_into(eps, s0, so, sig, c))),
            ("native unchecked", lambda: native(False)),
            ("atomic=False", lambda: timed(lambda: model.update_into(eps, s0, so, sig, c, atomic=False))),
            ("update", lambda: timed(lambda: model.update(eps, s0))),
        ):
            w, u = f()
            wall[k].append(w)
            cpu[k].append(u)
    print(f"{n} points x {model.ndir} directions ({a.rule}), with tangent, "
          f"{100 * sliding:.0f} % of directions sliding, {a.repeat} repetitions alternated")
    bw = statistics.median(wall["native checked"])
    bc = statistics.mean(cpu["native checked"])
    for k in wall:
        w, u = statistics.median(wall[k]), statistics.mean(cpu[k])
        print(f"{k:16s} wall median {n / w / 1e6:6.3f} Mpoints/s (range {n / max(wall[k]) / 1e6:.3f}-"
              f"{n / min(wall[k]) / 1e6:.3f}), ratio {bw / w:5.3f} | CPU {u * 1e3:7.1f} ms/run, ratio {bc / u:5.3f}")
    # Per repetition, each variant against the native checked run of the same
    # repetition (seconds apart, so a machine whose speed drifts between
    # repetitions -- a shared VM -- weighs on both alike): median and range.
    print("paired with native checked of the same repetition (throughput ratio, wall | CPU):")
    for k in wall:
        if k == "native checked":
            continue
        rw = sorted(b / x for b, x in zip(wall["native checked"], wall[k]))
        rc = sorted(b / x for b, x in zip(cpu["native checked"], cpu[k]))
        print(f"  {k:16s} wall median {statistics.median(rw):5.3f} (range {rw[0]:.3f}-{rw[-1]:.3f})"
              f" | CPU median {statistics.median(rc):5.3f} (range {rc[0]:.3f}-{rc[-1]:.3f})")


if __name__ == "__main__":
    main()
