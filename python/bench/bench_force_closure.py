# Grasps per second through fcstudy.force_closure (the Python batch call)
# beside the C++ path on the same grasps: `fcstudy classify` on them written
# as a .grasps file (one thread, reading included) and the kernel alone
# (`fcstudy bench` prints ns per test on prepared inputs). The grasps are
# `fcstudy bench`'s kind: contacts on a circle of radius 100, inward normals,
# mu = 1120/6351 (rounded to double here), seeded. The float64 arrays take
# the module's fast path in double, interval and filtered.
#   PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_force_closure.py [--n 1000000] [--cli build/fcstudy]
#       [--precision double,interval,filtered] [--no-cli]
import argparse
import os
import subprocess
import tempfile
import time

import numpy as np

import fcstudy

ap = argparse.ArgumentParser()
ap.add_argument("--n", type=int, default=1_000_000)
ap.add_argument("--seed", type=int, default=1)
ap.add_argument("--cli", default="build/fcstudy")
ap.add_argument("--kernel", default="ns")
ap.add_argument("--precision", default="filtered", help="one precision or a comma-separated list")
ap.add_argument("--threads", default="0,1", help="comma-separated thread counts (0: every core)")
ap.add_argument("--no-cli", action="store_true", help="skip the `fcstudy classify` comparison")
a = ap.parse_args()

rng = np.random.default_rng(a.seed)
angles = rng.uniform(0, 2 * np.pi, size=(a.n, 3))
points = 100 * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
normals = -points
mu = 1120 / 6351


def timed(f):
    t = time.perf_counter()
    out = f()
    return out, time.perf_counter() - t


print(f"{a.n} grasps, kernel {a.kernel}, float64 arrays")
print(f"{'path':62} {'seconds':>8} {'grasps/s':>12}")
for precision in a.precision.split(","):
    for threads in (int(t) for t in a.threads.split(",")):
        v, s = timed(lambda: fcstudy.force_closure(points, normals, mu, kernel=a.kernel, precision=precision,
                                                    threads=threads))
        name = f"fcstudy.force_closure {precision}, threads={threads or os.cpu_count()}"
        print(f"{name:62} {s:8.2f} {a.n / s:12,.0f}   (force closure {int((v == 1).sum())})", flush=True)
    if a.no_cli:
        continue
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "bench.grasps")
        _, s = timed(lambda: fcstudy.write_grasps(path, points, normals, mu))
        print(f"{'fcstudy.write_grasps (for the CLI run)':62} {s:8.2f} {a.n / s:12,.0f}")
        out, s = timed(lambda: subprocess.run([a.cli, "classify", "--kernel", a.kernel, "--precision", precision,
                                               path], check=True, capture_output=True, text=True).stdout)
        print(f"{'fcstudy classify ' + precision + ' (C++, 1 thread, parsing included)':62} {s:8.2f} {a.n / s:12,.0f}")
        assert out.split() == [{1: "1", 0: "0", -1: "?"}[x] for x in v.tolist()], "the CLI and the module disagree"
