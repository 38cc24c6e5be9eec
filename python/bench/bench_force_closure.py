# Grasps per second through fcstudy.force_closure (the Python batch call) on
# float64 arrays, beside the C++ batch API on the same grasps: the one call
# fc::force_closure(GraspBatch, ...) on them laid out beforehand
# (fcstudy._batch_seconds, one thread: the API alone, without the module's
# conversion, checks and chunking), and optionally `fcstudy classify` on them
# written as a .grasps file (one thread, parsing included). Then N-contact
# float64 arrays (M, N, 2) through force_closure (ns-n), and write_grasps.
# Each row gives the wall clock and, for one thread, the processor time (on a
# loaded machine the thread waits for a core: its CPU time is the figure that
# compares, and the ratio to the C++ call is taken on it).
# The three-contact grasps are `fcstudy bench`'s kind: contacts on a circle of
# radius 100, inward normals, mu = 1120/6351 (rounded to double here), seeded.
#   PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_force_closure.py [--n 1000000]
#       [--kernel ns,ns-hom] [--precision double,filtered] [--threads 1,0] [--cli build/fcstudy]
#       [--n-contacts 4,16] [--n-grasps 100000]
import argparse
import os
import resource
import subprocess
import tempfile
import time

import numpy as np

import fcstudy

ap = argparse.ArgumentParser()
ap.add_argument("--n", type=int, default=1_000_000)
ap.add_argument("--seed", type=int, default=1)
ap.add_argument("--cli", default="build/fcstudy")
ap.add_argument("--kernel", default="ns,ns-hom", help="one kernel or a comma-separated list")
ap.add_argument("--precision", default="double,filtered", help="one precision or a comma-separated list")
ap.add_argument("--threads", default="1,0", help="comma-separated thread counts (0: every core)")
ap.add_argument("--with-cli", action="store_true", help="also time `fcstudy classify` on a written file")
ap.add_argument("--n-contacts", default="4,16", help="N of the N-contact rows (empty: none)")
ap.add_argument("--n-grasps", type=int, default=100_000, help="grasps of each N-contact row")
ap.add_argument("--n-precision", default="double,filtered")
a = ap.parse_args()

rng = np.random.default_rng(a.seed)


def circle_grasps(m, n):
    angles = rng.uniform(0, 2 * np.pi, size=(m, n))
    points = 100 * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    return points, -points


def cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)  # every thread of the process
    return r.ru_utime + r.ru_stime


def timed(f):
    t, c = time.perf_counter(), cpu()
    out = f()
    return out, time.perf_counter() - t, cpu() - c


def row(name, seconds, cpu_seconds, m, note=""):
    c = f"{cpu_seconds:8.3f} {m / cpu_seconds:14,.0f}" if cpu_seconds else f"{'':8} {'':14}"
    print(f"{name:58} {seconds:8.3f} {m / seconds:14,.0f}  {c}  {note}", flush=True)


points, normals = circle_grasps(a.n, 3)
mu = 1120 / 6351
cores = os.cpu_count()
print(f"{a.n} circle grasps, float64 (M, 3, 2) arrays; lanes target: see `fcstudy bench`")
print(f"{'path':58} {'wall s':>8} {'grasps/s':>14}  {'CPU s':>8} {'per CPU s':>14}")
for kernel in a.kernel.split(","):
    for precision in a.precision.split(","):
        wall, cpp, closures = fcstudy._batch_seconds(points, normals, mu, kernel=kernel, precision=precision, passes=3)
        row(f"C++ fc::force_closure(GraspBatch) {kernel} {precision}, 1 thread", wall, cpp, a.n,
            "(wall: best of 3)")
        for threads in (int(t) for t in a.threads.split(",")):
            v, s, c = timed(lambda: fcstudy.force_closure(points, normals, mu, kernel=kernel, precision=precision,
                                                           threads=threads))
            assert int((v == 1).sum()) == closures, "the module and the batch call disagree"
            t = threads or cores
            if t == 1:
                row(f"fcstudy.force_closure {kernel} {precision}, 1 thread", s, c, a.n,
                    f"(CPU x{c / cpp:.2f} of the C++ call)")
            else:
                row(f"fcstudy.force_closure {kernel} {precision}, {t} threads", s, 0, a.n)
        if a.with_cli:
            with tempfile.TemporaryDirectory() as tmp:
                path = os.path.join(tmp, "bench.grasps")
                fcstudy.write_grasps(path, points, normals, mu)
                out, s, _ = timed(lambda: subprocess.run([a.cli, "classify", "--kernel", kernel, "--precision",
                                                          precision, path], check=True, capture_output=True,
                                                         text=True).stdout)
                row(f"fcstudy classify {kernel} {precision} (1 thread, parsing)", s, 0, a.n)
                assert out.split().count("1") == closures, "the CLI and the module disagree"

with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "w.grasps")
    _, s, c = timed(lambda: fcstudy.write_grasps(path, points, normals, mu))
    row(f"fcstudy.write_grasps float64 ({os.path.getsize(path) / 1e6:.0f} MB)", s, c, a.n)

for n in [int(x) for x in a.n_contacts.split(",") if x]:
    p, nr = circle_grasps(a.n_grasps, n)
    for precision in a.n_precision.split(","):
        for threads in (int(t) for t in a.threads.split(",")):
            _, s, c = timed(lambda: fcstudy.force_closure(p, nr, mu, kernel="ns-n", precision=precision,
                                                           threads=threads))
            t = threads or cores
            row(f"fcstudy.force_closure ns-n {precision}, N = {n}, {t} thread{'s' if t > 1 else ''}", s,
                c if t == 1 else 0, a.n_grasps)
