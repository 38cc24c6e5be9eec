# read_grasps / write_grasps: a seeded round trip is exact (every number is
# written losslessly and read back as the same rational); bad files raise
# ValueError with `file:line: reason`, missing ones OSError.
from fractions import Fraction

import numpy as np
import pytest

import fcstudy


def random_rational(rng):
    kind = rng.randrange(4)
    if kind == 0:
        return Fraction(rng.randrange(-10**6, 10**6), rng.randrange(1, 10**6))
    if kind == 1:
        return Fraction(rng.randrange(-2**60, 2**60)) / 2**rng.randrange(0, 1100)  # dyadic, beyond doubles too
    if kind == 2:
        return Fraction(rng.randrange(-1000, 1000))
    return Fraction(rng.uniform(-1e3, 1e3))


def random_grasps(rng, m, dim):
    shape = (m, 3, dim)
    p = np.array([random_rational(rng) for _ in range(m * 3 * dim)], dtype=object).reshape(shape)
    n = np.array([random_rational(rng) or Fraction(1) for _ in range(m * 3 * dim)], dtype=object).reshape(shape)
    return p, n


@pytest.mark.parametrize("dim,suffix", [(2, ".grasps"), (3, ".grasps3")])
def test_exact_round_trip(tmp_path, rng, dim, suffix):
    m = 40
    p, n = random_grasps(rng, m, dim)
    per_grasp = np.array([abs(random_rational(rng)) or Fraction(1, 3) for _ in range(m)], dtype=object)
    if dim == 2:  # a mu per contact: `mus` lines
        mu = np.array([[abs(random_rational(rng)) or Fraction(1, 7) for _ in range(3)] for _ in range(m)],
                      dtype=object)
        mu[::2] = per_grasp[::2, None]  # and some plain lines
    else:
        mu = per_grasp
    expected = np.array([rng.choice([-1, 0, 1]) for _ in range(m)])
    path = tmp_path / ("g" + suffix)
    fcstudy.write_grasps(str(path), p, n, mu, expected=expected)
    g = fcstudy.read_grasps(str(path))
    assert g["points"].dtype == object and g["points"].tolist() == p.tolist()
    assert g["normals"].tolist() == n.tolist()
    want_mu = mu.tolist() if dim == 2 else [[x] * 3 for x in mu]
    assert g["mu"].tolist() == want_mu
    assert g["expected"].tolist() == expected.tolist()
    assert all(isinstance(x, Fraction) for x in g["points"].ravel())
    assert len(set(g["line"].tolist())) == m


def test_float64_round_trip_is_bit_exact(tmp_path, rng):
    p = np.array([rng.uniform(-1, 1) * 2.0**rng.randrange(-1070, 1020) for _ in range(60)]).reshape(10, 3, 2)
    n = p[:, ::-1, :].copy()
    n[n == 0] = 1.0
    path = tmp_path / "f.grasps"
    fcstudy.write_grasps(str(path), p, n, 0.1)
    g = fcstudy.read_grasps(str(path), exact=False)
    assert g["points"].dtype == np.float64
    assert (g["points"] == p).all() and (g["normals"] == n).all() and (g["mu"] == 0.1).all()
    exact = fcstudy.read_grasps(str(path))
    assert exact["mu"][0, 0] == Fraction(0.1)  # the double's exact binary value, not 1/10
    assert (exact["expected"] == -1).all()


def bad_file(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_bad_lines_name_file_and_line(tmp_path):
    good = "0 2 0 -2  -2 -1 2 1  2 -1 -2 1  1/2\n"
    path = bad_file(tmp_path, "bad.grasps", "# comment\n" + good + "0 2 0 -2  -2 -1 2 1  2 -1 -2 1  nan\n" +
                    good + "1 2 3\n")
    with pytest.raises(ValueError) as e:
        fcstudy.read_grasps(path)
    lines = str(e.value).splitlines()
    assert lines[0].startswith(path + ":3: ") and "nan" in lines[0]
    assert lines[1].startswith(path + ":5: ") and "wrong number of tokens" in lines[1]
    path = bad_file(tmp_path, "zero.grasps", good + "0 2 0 0  -2 -1 2 1  2 -1 -2 1  1/2\n")
    with pytest.raises(ValueError, match=r"zero.grasps:2: contact 1: zero normal"):
        fcstudy.read_grasps(path)
    with pytest.raises(ValueError, match=r"empty.grasps: no grasps"):
        fcstudy.read_grasps(bad_file(tmp_path, "empty.grasps", "# nothing\n"))
    with pytest.raises(ValueError, match=r"b.grasps3:1: mu must be > 0"):
        fcstudy.read_grasps(bad_file(tmp_path, "b.grasps3", "0 0 0 0 1 0  1 0 0 0 -1 0  2 0 0 0 0 1  -1\n"))


def test_forms_without_normals_are_refused(tmp_path):
    cone = bad_file(tmp_path, "c.grasps", "cone 0 0 1 1 1 -1  1 0 -1 1 -1 -1  0 1 0 -1 1 -1\n")
    with pytest.raises(ValueError, match=r"c.grasps:1: a cone line has no normal and mu"):
        fcstudy.read_grasps(cone)
    edges = bad_file(tmp_path, "e.grasps3", "edges 1  0 0 0 0 0 1  1 0 0 -1 0 0  0 1 0 0 -1 0\n")
    with pytest.raises(ValueError, match=r"e.grasps3:1: a polyhedral \(edges\) line"):
        fcstudy.read_grasps(edges)


def test_read_errors_and_write_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        fcstudy.read_grasps(str(tmp_path / "missing.grasps"))
    with pytest.raises(ValueError, match="beyond the doubles"):
        fcstudy.read_grasps(bad_file(tmp_path, "huge.grasps", "0 2 0 -2  -2 -1 2 1  2 -1 -2 1e400  1/2\n"),
                            exact=False)
    p = np.zeros((1, 3, 3))
    n = np.ones((1, 3, 3))
    with pytest.raises(ValueError, match="different mu"):
        fcstudy.write_grasps(str(tmp_path / "x.grasps3"), p, n, np.array([[1, 2, 3]]))
    with pytest.raises(ValueError, match=r"points: expected shape \(M, 3, 2\)"):
        fcstudy.write_grasps(str(tmp_path / "x.grasps"), p, n, 0.5)
    with pytest.raises(ValueError, match=r"expected\[0\] must be 0, 1 or -1, got 2"):
        fcstudy.write_grasps(str(tmp_path / "x.grasps3"), p, n, 0.5, expected=[2])
    with pytest.raises(ValueError, match=r"expected: shape \(1,\)"):
        fcstudy.write_grasps(str(tmp_path / "x.grasps3"), p, n, 0.5, expected=[1, 0])
    with pytest.raises(ValueError, match="mu must be > 0"):
        fcstudy.write_grasps(str(tmp_path / "x.grasps3"), p, n, 0)
    (tmp_path / "file").write_text("")
    with pytest.raises(OSError):
        fcstudy.write_grasps(str(tmp_path / "file" / "x.grasps3"), p, n, 0.5)
    assert not (tmp_path / "x.grasps3").exists()
