# The module's verdicts equal the command line's on the test corpora, for
# exact inputs (object arrays of Fractions) and for float64 inputs (the
# nearest doubles, which is what a double build of the command line sees),
# and equal the exact verdicts the regression corpora state (found by the
# independent exact reference, hull-exact, when the corpora were made).
import subprocess

import numpy as np
import pytest

import fcstudy
from conftest import CLI, REGRESSION, REPO, cli_verdicts


def test_corpora_exist():
    assert len(REGRESSION) >= 10


@pytest.mark.parametrize("path", REGRESSION, ids=lambda p: p.name)
@pytest.mark.parametrize("kernel,precision", [("ns", "filtered"), ("ns-hom", "exact"), ("ns", "interval")])
def test_exact_inputs_agree_with_cli(path, kernel, precision):
    g = fcstudy.read_grasps(str(path))
    got = fcstudy.force_closure(g["points"], g["normals"], g["mu"], kernel=kernel, precision=precision)
    assert got.dtype == np.int8
    assert got.tolist() == cli_verdicts("classify", path, kernel, precision)
    if precision != "interval":
        stated = g["expected"] >= 0
        assert (got[stated] == g["expected"][stated]).all()


@pytest.mark.parametrize("path", REGRESSION, ids=lambda p: p.name)
@pytest.mark.parametrize("kernel", ["ns", "bm", "gjk", "zc"])
def test_float64_inputs_agree_with_double_cli(path, kernel):
    try:
        g = fcstudy.read_grasps(str(path), exact=False)
    except ValueError as e:  # a number no double holds (the overflow regressions)
        assert "is beyond the doubles" in str(e)
        pytest.skip(str(e))
    assert g["points"].dtype == np.float64
    got = fcstudy.force_closure(g["points"], g["normals"], g["mu"], kernel=kernel, precision="double")
    assert got.tolist() == cli_verdicts("classify", path, kernel, "double")


def test_spatial_corpus_agrees_with_cli(tmp_path):
    path = tmp_path / "gen.grasps3"
    subprocess.run([CLI, "corpus", "gen3d", "--family", "all", "--n", "20", "--seed", "5", "-o", str(path)],
                   check=True, capture_output=True)
    # Keep the circular lines: read_grasps gives normals and mu, which polyhedral lines lack.
    circular = tmp_path / "circular.grasps3"
    circular.write_text("".join(l for l in path.read_text().splitlines(True) if not l.startswith("edges")))
    g = fcstudy.read_grasps(str(circular))
    assert len(g["line"]) > 20
    for kernel in ["ns", "hull-exact"]:
        got = fcstudy.force_closure3d(g["points"], g["normals"], g["mu"], kernel=kernel, precision="exact")
        assert got.tolist() == cli_verdicts("classify3d", circular, kernel, "exact")
    got = fcstudy.force_closure3d(g["points"], g["normals"], g["mu"])  # ns, filtered
    assert got.tolist() == cli_verdicts("classify3d", circular, "ns", "filtered")


def test_large_batch_in_parallel_equals_one_thread():
    # Enough grasps for the parallel path; every copy has its corpus verdict.
    g = fcstudy.read_grasps(str(REPO / "corpus" / "regression" / "ns-double.grasps"), exact=False)
    reps = 400
    p, n, mu = (np.tile(a, (reps,) + (1,) * (a.ndim - 1)) for a in (g["points"], g["normals"], g["mu"]))
    one = fcstudy.force_closure(g["points"], g["normals"], g["mu"], precision="exact")
    many = fcstudy.force_closure(p, n, mu, precision="exact", threads=0)
    assert many.tolist() == np.tile(one, reps).tolist()
    assert fcstudy.force_closure(p, n, mu, precision="exact", threads=1).tolist() == many.tolist()


def test_kernels_match_cli_listing():
    out = subprocess.run([CLI, "kernels", "--csv"], check=True, capture_output=True, text=True).stdout
    import csv, io
    rows = list(csv.DictReader(io.StringIO(out)))
    ks = fcstudy.kernels()
    assert [(k["name"], k["command"], k["contacts"]) for k in ks] == [(r["name"], r["command"], r["contacts"]) for r in rows]
    for k, r in zip(ks, rows):
        assert ", ".join(k["precisions"]) == r["precisions"]
        assert k["limits"] == r["blind_spot"] and k["summary"] == r["summary"] and k["source"] == r["source"]
    assert {k["dim"] for k in ks} == {2, 3}
    ns = next(k for k in ks if k["name"] == "ns" and k["dim"] == 2)
    assert "mpfr:BITS" in ns["precisions"] and "filtered" in ns["precisions"]


def test_version_is_the_cli_version():
    out = subprocess.run([CLI, "--version"], check=True, capture_output=True, text=True).stdout
    assert fcstudy.__version__ in out
