# N-contact grasps as arrays: force_closure on (M, N, 2) arrays agrees with
# `fcstudy classify` on the `n` lines of a generated N-family corpus (whose
# stated verdicts come from the independent exact reference hull-exact),
# hand-derived grasps, every error case, and the exact round trip of
# write_grasps / read_grasps through `n` lines.
import subprocess
from fractions import Fraction

import numpy as np
import pytest

import fcstudy
from conftest import CLI, cli_verdicts

FAMILIES = "n-generic,n-line,n-zero-torque,n-repeated,n-boundary,n-scaled"


@pytest.fixture
def n_corpus(tmp_path, rng):
    seed = rng.randrange(1 << 31)
    path = tmp_path / "n.grasps"
    subprocess.run([CLI, "corpus", "gen", "--n-family", FAMILIES, "--n", "12", "--contacts", "1,9", "--seed",
                    str(seed), "--expected", "-o", str(path)], check=True, capture_output=True)
    return path


def verdicts_by_line(path, kernel, precision):
    lines = [i + 1 for i, l in enumerate(path.read_text().splitlines()) if l.strip() and not l.startswith("#")]
    return dict(zip(lines, cli_verdicts("classify", path, kernel, precision)))


def test_read_groups_every_n_line(n_corpus):
    g = fcstudy.read_grasps(str(n_corpus))
    assert g["points"].shape == (0, 3, 2)  # no three-contact lines in this file
    assert sum(len(group["line"]) for group in g["n"].values()) == 6 * 12
    assert len(g["n"]) > 3  # several N
    for n, group in g["n"].items():
        k = len(group["line"])
        assert group["points"].shape == (k, n, 2) and group["normals"].shape == (k, n, 2)
        assert group["mu"].shape == (k, n) and group["expected"].shape == (k,)
        assert all(isinstance(x, Fraction) for x in group["mu"].ravel())
        assert (group["expected"] >= 0).all()  # --expected states every verdict


@pytest.mark.parametrize("kernel,precision", [("ns-n", "exact"), ("ns-n", "filtered"), ("ns-n", "interval"),
                                              ("ns-n", "double"), ("lp", "double"), ("hull-exact", "exact"),
                                              ("qhull", "double")])
def test_exact_inputs_agree_with_cli(n_corpus, kernel, precision):
    g = fcstudy.read_grasps(str(n_corpus))
    want = verdicts_by_line(n_corpus, kernel, precision)
    checked = 0
    for n, group in g["n"].items():
        if n == 3 and kernel in ("hull-exact", "qhull") and not (group["mu"] > 0).all():
            continue  # N = 3 with a kernel of both catalogues is the three-contact test: mu > 0 only
        got = fcstudy.force_closure(group["points"], group["normals"], group["mu"], kernel=kernel,
                                    precision=precision)
        assert got.dtype == np.int8 and got.shape == (len(group["line"]),)
        assert got.tolist() == [want[l] for l in group["line"].tolist()], (n, kernel, precision)
        if precision in ("exact", "filtered"):
            assert got.tolist() == group["expected"].tolist()  # hull-exact's, stated by the corpus
        checked += len(got)
    assert checked >= 50


def test_float64_inputs_agree_with_cli(n_corpus):
    # The families' numbers (2^-8 grids, integers, k/16, 2^+-600) are all doubles.
    exact = fcstudy.read_grasps(str(n_corpus))
    g = fcstudy.read_grasps(str(n_corpus), exact=False)
    want = verdicts_by_line(n_corpus, "ns-n", "filtered")
    for n, group in g["n"].items():
        assert group["points"].dtype == np.float64
        assert [Fraction(x) for x in group["points"].ravel()] == list(exact["n"][n]["points"].ravel())
        got = fcstudy.force_closure(group["points"], group["normals"], group["mu"], kernel="ns-n")
        assert got.tolist() == [want[l] for l in group["line"].tolist()]


def test_hand_derived():
    # Two antipodal contacts pushing at each other: force closure with any
    # friction (the segment lies inside both cones), never without (two
    # collinear forces span no torque).
    p2 = np.array([[[1.0, 0.0], [-1.0, 0.0]]])
    n2 = np.array([[[-1.0, 0.0], [1.0, 0.0]]])
    assert fcstudy.force_closure(p2, n2, 0.5, kernel="ns-n").tolist() == [1]
    assert fcstudy.force_closure(p2, n2, 0.0, kernel="ns-n").tolist() == [0]
    # Four frictionless contacts on a square pushing at its centre: every
    # force passes through the centre, so no torque about it: not force
    # closure. Offsetting the lines of action so that the x pair has torque
    # +1/2 each and the y pair -1/2 each: with weights a (x pair) and c (y
    # pair), a - c = 0 balances them, rank 3: force closure.
    p4 = np.array([[[1, 0], [-1, 0], [0, 1], [0, -1]]] * 2, dtype=object)
    n4 = np.array([[[-1, 0], [1, 0], [0, -1], [0, 1]]] * 2, dtype=object)
    p4[1] = [[1, "1/2"], [-1, "-1/2"], ["1/2", 1], ["-1/2", -1]]  # torques +, +, -, -
    got = fcstudy.force_closure(p4, n4, 0, kernel="ns-n", precision="exact")
    assert got.tolist() == [0, 1]
    # mu per contact (M, N) and per grasp (M,): one frictionless contact of the
    # antipodal pair is enough to lose force closure.
    assert fcstudy.force_closure(np.repeat(p2, 2, 0), np.repeat(n2, 2, 0), np.array([[0.5, 0.5], [0.5, 0.0]]),
                                 kernel="ns-n").tolist() == [1, 0]
    assert fcstudy.force_closure(np.repeat(p2, 2, 0), np.repeat(n2, 2, 0), np.array([0.25, 0]),
                                 kernel="ns-n").tolist() == [1, 0]


def test_the_rule_for_which_test_runs():
    s = np.sqrt(3.0)
    p = np.array([[[0, 2], [-s, -1], [s, -1]]])
    n = np.array([[[0, -2], [s, 1], [-s, 1]]])
    assert fcstudy.force_closure(p, n, 0.5).tolist() == [1]  # ns, N = 3: the three-contact test
    assert fcstudy.force_closure(p, n, 0.5, kernel="ns-n").tolist() == [1]
    assert fcstudy.force_closure(p, n, 0.0, kernel="ns-n").tolist() == [0]  # frictionless: no torque
    with pytest.raises(ValueError, match="mu must be > 0"):  # three-contact test: mu > 0
        fcstudy.force_closure(p, n, 0.0, kernel="ns")
    with pytest.raises(ValueError, match="mu must be > 0"):  # hull-exact on N = 3: three-contact too
        fcstudy.force_closure(p, n, 0.0, kernel="hull-exact", precision="exact")
    with pytest.raises(ValueError, match="ns-n"):  # a three-contact kernel on N != 3
        fcstudy.force_closure(np.zeros((1, 4, 2)), np.ones((1, 4, 2)), 0.5, kernel="ns")
    got = fcstudy.force_closure(np.zeros((2, 4, 2)), np.ones((2, 4, 2)), 0.5, kernel="hull-exact", precision="exact")
    assert got.tolist() == [0, 0]  # N = 4, a kernel of both catalogues: the N-contact one


@pytest.mark.parametrize("points,normals,mu,kernel,precision,match", [
    (np.zeros((2, 5)), np.ones((2, 5)), 0.5, "ns-n", "filtered", "expected shape"),
    (np.zeros((2, 5, 3)), np.ones((2, 5, 3)), 0.5, "ns-n", "filtered", "expected shape"),
    (np.zeros((2, 0, 2)), np.ones((2, 0, 2)), 0.5, "ns-n", "filtered", "expected shape"),
    (np.zeros((1, 100001, 2)), np.ones((1, 100001, 2)), 0.5, "ns-n", "filtered", "expected shape"),
    (np.zeros((2, 5, 2)), np.ones((2, 4, 2)), 0.5, "ns-n", "filtered", "normals: expected the shape"),
    (np.zeros((2, 5, 2)), np.ones((2, 5, 2)), np.ones((2, 4)), "ns-n", "filtered", "mu: expected"),
    (np.zeros((2, 5, 2)), np.ones((2, 5, 2)), np.ones(3), "ns-n", "filtered", "mu: expected"),
    (np.full((2, 5, 2), np.nan), np.ones((2, 5, 2)), 0.5, "ns-n", "filtered", r"points\[0, 0, 0\] is NaN"),
    (np.zeros((2, 5, 2)), np.full((2, 5, 2), np.inf), 0.5, "ns-n", "filtered", "is infinite"),
    (np.zeros((2, 5, 2)), np.ones((2, 5, 2)), np.nan, "ns-n", "filtered", "mu is NaN"),
    (np.zeros((2, 5, 2)), np.ones((2, 5, 2)), -0.5, "ns-n", "filtered", "mu must be >= 0"),
    (np.zeros((2, 5, 2)), np.zeros((2, 5, 2)), 0.5, "ns-n", "filtered", r"normals\[0, 0\]: zero normal"),
    (np.zeros((2, 5, 2)), np.ones((2, 5, 2)), 0.5, "nosuch", "filtered", "unknown kernel"),
    (np.zeros((2, 5, 2)), np.ones((2, 5, 2)), 0.5, "lp", "exact", "does not run in precision"),
    (np.zeros((2, 5, 2)), np.ones((2, 5, 2)), 0.5, "ns-n", "quad", "precision"),
    (np.zeros((2, 5, 2)), np.ones((2, 5, 2)), 0.5, "zc", "double", "ns-n"),
    (np.array([[["1/0", 0]] * 5] * 2, dtype=object), np.ones((2, 5, 2)), 0.5, "ns-n", "filtered", "bad number"),
])
def test_bad_inputs_raise_value_error(points, normals, mu, kernel, precision, match):
    with pytest.raises(ValueError, match=match):
        fcstudy.force_closure(points, normals, mu, kernel=kernel, precision=precision)


def test_epsilon_is_refused_on_the_n_contact_path():
    with pytest.raises(ValueError, match="epsilon"):
        fcstudy.force_closure(np.zeros((1, 5, 2)), np.ones((1, 5, 2)), 0.5, kernel="ns-n", epsilon=1e-3)


def random_n_arrays(rng, m, n):
    def q():
        return Fraction(rng.randrange(-10**6, 10**6), rng.randrange(1, 10**4))
    p = np.array([q() for _ in range(m * n * 2)], dtype=object).reshape(m, n, 2)
    nn = np.array([q() or Fraction(1) for _ in range(m * n * 2)], dtype=object).reshape(m, n, 2)
    mu = np.array([abs(q()) if rng.random() < 0.7 else Fraction(0) for _ in range(m * n)], dtype=object)
    return p, nn, mu.reshape(m, n)


@pytest.mark.parametrize("n", [1, 2, 5, 17])
def test_n_lines_round_trip(tmp_path, rng, n):
    p, nn, mu = random_n_arrays(rng, 9, n)
    expected = np.array([rng.choice([-1, 0, 1]) for _ in range(9)])
    path = tmp_path / "n.grasps"
    fcstudy.write_grasps(str(path), p, nn, mu, expected=expected)
    assert all(l.startswith(f"n {n} ") for l in path.read_text().splitlines() if not l.startswith("#"))
    g = fcstudy.read_grasps(str(path))
    assert list(g["n"]) == [n] and len(g["line"]) == 0
    group = g["n"][n]
    assert group["points"].tolist() == p.tolist() and group["normals"].tolist() == nn.tolist()
    assert group["mu"].tolist() == mu.tolist() and group["expected"].tolist() == expected.tolist()


def test_n_lines_of_three_and_a_mixed_file(tmp_path, rng, n_corpus):
    p, nn, mu = random_n_arrays(rng, 4, 3)
    path = tmp_path / "three.grasps"
    fcstudy.write_grasps(str(path), p, nn, mu, n_lines=True)  # N = 3 as `n 3` lines (mu = 0 allowed)
    g = fcstudy.read_grasps(str(path))
    assert len(g["line"]) == 0 and g["n"][3]["mu"].tolist() == mu.tolist()
    with pytest.raises(ValueError, match="mu must be > 0"):  # as three-contact lines, mu = 0 is refused
        fcstudy.write_grasps(str(path), p, nn, 0)
    # Every group of the generated corpus, written back and read again, is the same.
    g = fcstudy.read_grasps(str(n_corpus))
    for n, group in g["n"].items():
        again = tmp_path / f"g{n}.grasps"
        fcstudy.write_grasps(str(again), group["points"], group["normals"], group["mu"], expected=group["expected"],
                             n_lines=True)
        h = fcstudy.read_grasps(str(again))["n"][n]
        for key in ("points", "normals", "mu", "expected"):
            assert h[key].tolist() == group[key].tolist()


def test_mixed_three_and_n_lines(tmp_path):
    path = tmp_path / "mixed.grasps"
    path.write_text("0 2 0 -2  -1 -1 1 1  1 -1 -1 1  1/2\n"
                    "n 2  1 0 -1 0 1/2  -1 0 1 0 0  0\n"
                    "mus 0 0 0 1 1/3  1 0 0 1 1/4  3 0 0 1 1/5\n")
    g = fcstudy.read_grasps(str(path))
    assert g["line"].tolist() == [1, 3] and g["mu"][1].tolist() == [Fraction(1, 3), Fraction(1, 4), Fraction(1, 5)]
    assert g["n"][2]["line"].tolist() == [2] and g["n"][2]["expected"].tolist() == [0]
    assert g["n"][2]["mu"].tolist() == [[Fraction(1, 2), 0]]


def test_large_n_batch_in_parallel_equals_one_thread(n_corpus):
    g = fcstudy.read_grasps(str(n_corpus))
    n, group = max(g["n"].items(), key=lambda kv: len(kv[1]["line"]))
    reps = 400 // len(group["line"]) + 1  # past the 256 grasps the threads start at
    p, nn, mu = (np.concatenate([group[k]] * reps) for k in ("points", "normals", "mu"))
    one = fcstudy.force_closure(p, nn, mu, kernel="ns-n", threads=1)
    assert fcstudy.force_closure(p, nn, mu, kernel="ns-n", threads=2).tolist() == one.tolist()
    assert one.tolist() == np.concatenate([group["expected"]] * reps).tolist()


@pytest.mark.parametrize("kernel,precision", [("ns-n", "double"), ("ns-n", "interval"), ("ns-n", "filtered"),
                                              ("ns-n", "exact"), ("ns-n", "mpfr:60"), ("lp", "double"),
                                              ("hull-exact", "exact"), ("qhull", "double")])
def test_float64_n_contacts_equal_fraction_arrays(rng, kernel, precision):
    # float64 N-contact arrays (converted into a reused grasp, mpq_set_d) and
    # the same numbers as Fraction object arrays (converted once, up front):
    # the same verdicts, also near the boundary (normals tilted by 2^-k) and
    # with frictionless contacts.
    seed = rng.randrange(1 << 32)
    r = np.random.default_rng(seed)
    for n in (1, 2, 4, 7):
        m = 300
        angles = r.uniform(0, 2 * np.pi, size=(m, n))
        p = np.stack([np.cos(angles), np.sin(angles)], axis=-1) * 2.0 ** r.integers(-10, 10, size=(m, 1, 1))
        tilt = 2.0 ** -r.integers(1, 53, size=(m, n, 1)) * r.choice([-1, 0, 1], size=(m, n, 1))
        normals = -p + tilt * p[..., ::-1]
        normals[np.all(normals == 0, axis=-1)] = 1.0
        mu = r.choice([0.0, 2.0 ** -30, 1120 / 6351, 0.5], size=(m, n))
        fast = fcstudy.force_closure(p, normals, mu, kernel=kernel, precision=precision)
        frac = np.vectorize(Fraction, otypes=[object])
        exact = fcstudy.force_closure(frac(p), frac(normals), frac(mu), kernel=kernel, precision=precision)
        assert fast.tolist() == exact.tolist(), (n, seed)
