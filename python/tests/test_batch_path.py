# The float64 path of force_closure (python/batch_path.*: the arrays laid out
# as a GraspBatch and classified by the C++ batch API) gives the verdicts of
# the exact-rational path. The same numbers as object arrays of Fractions take
# the rational path (Classifier, one grasp at a time, an independent route),
# so each test runs both on identical values, for every three-contact kernel
# and precision the catalogue offers: the regression corpora and generated
# families (their nearest doubles), and seeded random near-degenerate grasps.
import subprocess
from fractions import Fraction

import numpy as np
import pytest

import fcstudy
from conftest import CLI, REGRESSION

MPFR_BITS = "mpfr:60"  # a precision the catalogue writes as mpfr:BITS


def catalogue_pairs():
    pairs = []
    for k in fcstudy.kernels():
        if k["dim"] == 2 and k["contacts"] == "3":
            pairs += [(k["name"], MPFR_BITS if p == "mpfr:BITS" else p) for p in k["precisions"]]
    return pairs


PAIRS = catalogue_pairs()
# The precisions the batch runs in vectorised lanes, and the rest (one grasp
# at a time through the batch): both kinds must be in the catalogue.
assert ("ns-hom", "filtered") in PAIRS and ("ns", "double") in PAIRS and ("zc", "double") in PAIRS
assert len(PAIRS) >= 30


def as_fractions(a):
    return np.vectorize(Fraction, otypes=[object])(a)


def both_paths(points, normals, mu, kernel, precision, **kw):
    assert points.dtype == np.float64 and normals.dtype == np.float64
    fast = fcstudy.force_closure(points, normals, mu, kernel=kernel, precision=precision, **kw)
    exact = fcstudy.force_closure(as_fractions(points), as_fractions(normals), as_fractions(mu), kernel=kernel,
                                  precision=precision, **kw)
    return fast.tolist(), exact.tolist()


def float_corpus(path):
    try:
        return fcstudy.read_grasps(str(path), exact=False)
    except ValueError as e:  # a number no double holds (the overflow regressions)
        assert "is beyond the doubles" in str(e)
        return None


@pytest.fixture(scope="module")
def corpora(tmp_path_factory):
    path = tmp_path_factory.mktemp("batch") / "families.grasps"
    # near:40 and scaled stress the filter (fallbacks); the seed is fixed so
    # that the corpus is the same in every run (the random test below varies).
    subprocess.run([CLI, "corpus", "gen", "--family", "all", "--n", "40", "--seed", "7", "-o", str(path)],
                   check=True, capture_output=True)
    out = []
    for p in [*REGRESSION, path]:
        g = float_corpus(p)
        if g is not None and len(g["line"]):
            out.append((p.name, g))
    return out


@pytest.mark.parametrize("kernel,precision", PAIRS)
def test_corpora_same_verdicts(kernel, precision, corpora):
    checked = 0
    for name, g in corpora:
        fast, exact = both_paths(g["points"], g["normals"], g["mu"], kernel, precision)
        assert fast == exact, name
        checked += len(fast)
        # One thread and every core: the chunks of the batch change nothing.
        assert fcstudy.force_closure(g["points"], g["normals"], g["mu"], kernel=kernel, precision=precision,
                                     threads=1).tolist() == fast
    assert checked > 300


def test_zc_with_its_own_epsilon_takes_the_rational_path(corpora):
    g = corpora[-1][1]
    fast, exact = both_paths(g["points"], g["normals"], g["mu"], "zc", "double", epsilon=1e-2)
    assert fast == exact


@pytest.mark.parametrize("kernel", ["ns", "ns-hom", "bm", "span"])
def test_random_near_degenerate_grasps(rng, kernel):
    # Contacts on a circle of radius r with normals to within 2^-k of its
    # centre, k up to 52, and mixed magnitudes: many grasps the filter cannot
    # decide, so the exact grasp is built and the fallback runs; more than
    # one lane block and chunk of the batch.
    m = 5000
    seed = rng.randrange(1 << 32)
    r = np.random.default_rng(seed)
    angles = r.uniform(0, 2 * np.pi, size=(m, 3))
    radius = 2.0 ** r.integers(-20, 20, size=(m, 1, 1))
    points = radius * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    tilt = 2.0 ** -r.integers(1, 53, size=(m, 3, 1)) * r.choice([-1, 0, 1], size=(m, 3, 1))
    normals = -points + tilt * points[..., ::-1]
    normals[np.all(normals == 0, axis=-1)] = 1.0
    mu = r.choice([1120 / 6351, 2.0 ** -30, 0.5, 3.0], size=(m, 3))
    for precision in [p for k, p in PAIRS if k == kernel and p != "exact" and p != MPFR_BITS]:
        fast, exact = both_paths(points, normals, mu, kernel, precision)
        assert fast == exact, (kernel, precision, seed)


def test_mixed_dtypes_take_the_rational_path():
    # Not all float64 (mu an object array): the rational path, same verdicts.
    s = np.sqrt(3.0)
    p = np.array([[[0, 2], [-s, -1], [s, -1]]])
    n = np.array([[[0, -2], [s, 1], [-s, 1]]])
    assert fcstudy.force_closure(p, n, np.array(Fraction(1, 2), dtype=object)).tolist() == [1]
    assert fcstudy.force_closure(p, n, 0.5).tolist() == [1]


def good_arrays(m=300):
    angles = np.linspace(0, 2 * np.pi, 3 * m, endpoint=False).reshape(m, 3)
    p = np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    return p, -p, np.full((m, 3), 0.25)


@pytest.mark.parametrize("kernel,precision", [("ns-hom", "filtered"), ("ns", "double"), ("bm", "exact")])
@pytest.mark.parametrize("spoil,error,message", [
    (lambda p, n, mu: p.__setitem__((299, 2, 1), np.nan), ValueError, r"points\[299, 2, 1\] is NaN"),
    (lambda p, n, mu: n.__setitem__((7, 0, 0), np.inf), ValueError, r"normals\[7, 0, 0\] is infinite"),
    (lambda p, n, mu: mu.__setitem__((3, 1), -np.inf), ValueError, r"mu\[3, 1\] is infinite"),
    (lambda p, n, mu: n.__setitem__((280, 1), 0.0), ValueError, r"normals\[280, 1\]: zero normal"),
    (lambda p, n, mu: mu.__setitem__((5, 2), 0.0), ValueError, r"mu\[5, 2\]: mu must be > 0"),
])
def test_bad_values_raise_before_any_verdict(kernel, precision, spoil, error, message):
    p, n, mu = good_arrays()
    spoil(p, n, mu)
    with pytest.raises(error, match=message):
        fcstudy.force_closure(p, n, mu, kernel=kernel, precision=precision)


@pytest.mark.parametrize("make,message", [
    (lambda p, n, mu: (p[:, :, :1], n, mu), r"points: expected shape \(M, 3, 2\)"),
    (lambda p, n, mu: (p, n[:-1], mu), r"normals: expected the shape of points"),
    (lambda p, n, mu: (p, n, mu[:-1]), r"mu: expected a scalar"),
    (lambda p, n, mu: (p.reshape(-1, 2), n.reshape(-1, 2), mu), r"points: expected shape \(M, 3, 2\)"),
    (lambda p, n, mu: (p[:, :2], n[:, :2], mu[:, :2]), r"kernel 'ns-hom' takes three contacts"),
])
def test_bad_shapes_raise(make, message):
    with pytest.raises(ValueError, match=message):
        fcstudy.force_closure(*make(*good_arrays()), kernel="ns-hom", precision="filtered")


def test_a_precision_the_kernel_refuses_raises():
    with pytest.raises(ValueError, match="precision"):
        fcstudy.force_closure(*good_arrays(), kernel="zc", precision="filtered")
