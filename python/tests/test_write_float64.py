# write_grasps on float64 three-contact arrays writes each line straight from
# the doubles (corpus/grasps_io.hpp, append_grasp_line): the text must be the
# one the exact route wrote before, byte for byte, and read back to the same
# doubles. Two references: a file the earlier writer made from the sample of
# sample_arrays.py (data/write_grasps_sample.grasps), and the same numbers
# given as Fraction object arrays now (which still take the exact route).
import pathlib
from fractions import Fraction

import numpy as np

import fcstudy
from sample_arrays import sample_arrays

SAMPLE = pathlib.Path(__file__).parent / "data" / "write_grasps_sample.grasps"


def as_fractions(a):
    return np.vectorize(Fraction, otypes=[object])(a)


def test_sample_text_is_byte_identical_to_the_earlier_writer(tmp_path):
    p, n, mu, e = sample_arrays()
    path = tmp_path / "s.grasps"
    fcstudy.write_grasps(str(path), p, n, mu, expected=e)
    assert path.read_bytes() == SAMPLE.read_bytes()
    text = SAMPLE.read_text()
    assert "mus  " in text and "p-1074" in text and " 0 " in text  # the sample has what it is meant to have


def test_sample_reads_back_to_the_same_doubles(tmp_path):
    p, n, mu, e = sample_arrays()
    path = tmp_path / "s.grasps"
    fcstudy.write_grasps(str(path), p, n, mu, expected=e)
    g = fcstudy.read_grasps(str(path), exact=False)
    assert np.array_equal(g["points"], p) and np.array_equal(g["normals"], n) and np.array_equal(g["mu"], mu)
    assert g["expected"].tolist() == e.tolist()
    exact = fcstudy.read_grasps(str(path))
    assert exact["points"].ravel().tolist() == [Fraction(x) for x in p.ravel()]


def test_random_doubles_same_text_as_the_exact_route(tmp_path, rng):
    seed = rng.randrange(1 << 32)
    r = np.random.default_rng(seed)
    m = 2000
    bits = r.integers(0, 1 << 63, size=(m, 3, 2), dtype=np.int64) * r.choice([-1, 1], size=(m, 3, 2))
    p = bits.view(np.float64)
    p[~np.isfinite(p)] = 3.0
    n = r.uniform(-5, 5, size=(m, 3, 2)).round(r.integers(0, 6))
    n[np.all(n == 0, axis=-1)] = 1.0
    mu = np.where(r.random((m, 1)) < 0.5, 0.5, r.uniform(0.01, 3, size=(m, 3)))
    fast, exact = tmp_path / "fast.grasps", tmp_path / "exact.grasps"
    fcstudy.write_grasps(str(fast), p, n, mu)
    fcstudy.write_grasps(str(exact), as_fractions(p), as_fractions(n), as_fractions(mu))
    assert fast.read_bytes() == exact.read_bytes(), seed
    g = fcstudy.read_grasps(str(fast), exact=False)
    assert np.array_equal(g["points"], p) and np.array_equal(g["mu"], mu), seed
