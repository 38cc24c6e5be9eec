# The float64 fast path (python/fast_path.*: doubles straight into the
# kernel's number type, the exact grasp built only when the filter cannot
# decide) gives the verdicts of the exact-rational path. The same numbers as
# object arrays of Fractions take the rational path (Classifier), so each
# test runs both on identical values: the regression corpora and generated
# families (their nearest doubles), and seeded random near-degenerate grasps.
import subprocess
from fractions import Fraction

import numpy as np
import pytest

import fcstudy
from conftest import CLI, REGRESSION

KERNELS = ["ns", "ns-hom", "bm", "llc", "gjk"]
PRECISIONS = ["double", "interval", "filtered"]


def as_fractions(a):
    return np.vectorize(Fraction, otypes=[object])(a)


def both_paths(points, normals, mu, kernel, precision):
    fast = fcstudy.force_closure(points, normals, mu, kernel=kernel, precision=precision)
    exact = fcstudy.force_closure(as_fractions(points), as_fractions(normals), as_fractions(mu), kernel=kernel,
                                  precision=precision)
    return fast.tolist(), exact.tolist()


def float_corpus(path):
    try:
        return fcstudy.read_grasps(str(path), exact=False)
    except ValueError as e:  # a number no double holds (the overflow regressions)
        assert "is beyond the doubles" in str(e)
        return None


@pytest.fixture(scope="module")
def family_corpus(tmp_path_factory):
    path = tmp_path_factory.mktemp("fast") / "families.grasps"
    # near:40 and scaled stress the filter (fallbacks); the seed is fixed so
    # that the corpus is the same in every run (the random test below varies).
    subprocess.run([CLI, "corpus", "gen", "--family", "all", "--n", "60", "--seed", "7", "-o", str(path)],
                   check=True, capture_output=True)
    return path


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("precision", PRECISIONS)
def test_corpora_same_verdicts(kernel, precision, family_corpus):
    checked = 0
    for path in [*REGRESSION, family_corpus]:
        g = float_corpus(path)
        if g is None or len(g["line"]) == 0:
            continue
        fast, exact = both_paths(g["points"], g["normals"], g["mu"], kernel, precision)
        assert fast == exact, path.name
        checked += len(fast)
    assert checked > 400


@pytest.mark.parametrize("kernel", ["zc", "zw", "liu", "ccd", "qhull"])
def test_double_only_kernels_same_verdicts(kernel, family_corpus):
    g = float_corpus(family_corpus)
    fast, exact = both_paths(g["points"], g["normals"], g["mu"], kernel, "double")
    assert fast == exact


def test_zc_with_its_own_epsilon_takes_the_rational_path(family_corpus):
    g = float_corpus(family_corpus)
    got = fcstudy.force_closure(g["points"], g["normals"], g["mu"], kernel="zc", precision="double", epsilon=1e-2)
    want = fcstudy.force_closure(as_fractions(g["points"]), as_fractions(g["normals"]), as_fractions(g["mu"]),
                                 kernel="zc", precision="double", epsilon=1e-2)
    assert got.tolist() == want.tolist()


def test_random_near_degenerate_grasps(rng):
    # Contacts on a circle of radius r with normals to within 2^-k of its
    # centre, k up to 52, and mixed magnitudes: many grasps the filter cannot
    # decide, so the exact grasp is built and the fallback runs.
    m = 3000
    seed = rng.randrange(1 << 32)
    r = np.random.default_rng(seed)
    angles = r.uniform(0, 2 * np.pi, size=(m, 3))
    radius = 2.0 ** r.integers(-20, 20, size=(m, 1, 1))
    points = radius * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    tilt = 2.0 ** -r.integers(1, 53, size=(m, 3, 1)) * r.choice([-1, 0, 1], size=(m, 3, 1))
    normals = -points + tilt * points[..., ::-1]
    normals[np.all(normals == 0, axis=-1)] = 1.0
    mu = r.choice([1120 / 6351, 2.0 ** -30, 0.5, 3.0], size=(m, 3))
    for kernel in ["ns", "ns-hom"]:
        for precision in PRECISIONS:
            fast, exact = both_paths(points, normals, mu, kernel, precision)
            assert fast == exact, (kernel, precision, seed)


def test_mixed_dtypes_take_the_rational_path():
    # Not all float64 (mu an object array): the rational path, same verdicts.
    s = np.sqrt(3.0)
    p = np.array([[[0, 2], [-s, -1], [s, -1]]])
    n = np.array([[[0, -2], [s, 1], [-s, 1]]])
    assert fcstudy.force_closure(p, n, np.array(Fraction(1, 2), dtype=object)).tolist() == [1]
    assert fcstudy.force_closure(p, n, 0.5).tolist() == [1]
