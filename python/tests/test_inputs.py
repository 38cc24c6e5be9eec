# What the module accepts and what it refuses. Expected verdicts come from
# construction: three contacts 120 degrees apart on a circle with normals
# towards the centre are in force closure for any mu > 0 (the normals
# positively span the forces, the sums of all left and of all right cone
# edges are pure torques of both signs); contacts whose cones all hold
# forces with fy > 0 are not (no force pushes along -y).
import math
from fractions import Fraction

import numpy as np
import pytest

import fcstudy

# On the circle of radius 2 at 90, 210, 330 degrees: (0, 2), (-sqrt3, -1),
# (sqrt3, -1); sqrt3 is irrational, so use the nearest double: the normals
# are exactly -p, so the construction holds for these binary points too.
R3 = math.sqrt(3.0)
FC_POINTS = [[0.0, 2.0], [-R3, -1.0], [R3, -1.0]]
FC_NORMALS = [[-x, -y] for x, y in FC_POINTS]
NOT_POINTS = [[0.0, 0.0], [1.0, 0.0], [3.0, 0.0]]
NOT_NORMALS = [[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]]


def two_grasps(dtype=float):
    p = np.array([FC_POINTS, NOT_POINTS], dtype=np.float64)
    n = np.array([FC_NORMALS, NOT_NORMALS], dtype=np.float64)
    return p, n


def test_verdicts_by_construction_all_precisions():
    p, n = two_grasps()
    for precision in ["double", "interval", "exact", "filtered", "mpfr:80"]:
        assert fcstudy.force_closure(p, n, 0.5, precision=precision).tolist() == [1, 0], precision
    for kernel in ["ns-hom", "bm", "llc", "hull-exact", "qhull"]:
        precision = "exact" if kernel == "hull-exact" else "double"
        assert fcstudy.force_closure(p, n, 0.5, kernel=kernel, precision=precision).tolist() == [1, 0], kernel


def test_mu_forms_and_exact_number_forms():
    p, n = two_grasps()
    want = [1, 0]
    for mu in [0.5, Fraction(1, 2), "1/2", "0x1p-1", 1, np.array([0.5, 0.25]),
               np.array([[0.5, 0.25, 1], [0.5, 0.5, 0.5]], dtype=object),
               np.array(["1120/6351", "3/4"], dtype=object), np.array(["0.5", "1e-3"])]:
        assert fcstudy.force_closure(p, n, mu).tolist() == want, repr(mu)
    ints = np.array([[[0, 2], [-2, -1], [2, -1]]], dtype=np.int64)  # normals -p meet at the origin
    assert fcstudy.force_closure(ints, -ints, Fraction(1, 10)).tolist() == [1]
    objs = np.array([[[Fraction(0), "2"], [-2, Fraction(-1)], [2.0, "-1"]]], dtype=object)
    assert fcstudy.force_closure(objs, -ints, "1/10", precision="exact").tolist() == [1]
    big = np.array([[[0, 2 * 10**40], [-2 * 10**40, -10**40], [2 * 10**40, -10**40]]], dtype=object)
    assert fcstudy.force_closure(big, -ints, 0.1, precision="exact").tolist() == [1]
    assert fcstudy.force_closure(p.astype(np.float32), n, 0.5).tolist() == want


def test_empty_batch():
    out = fcstudy.force_closure(np.zeros((0, 3, 2)), np.zeros((0, 3, 2)), 0.5)
    assert out.dtype == np.int8 and out.shape == (0,)


def test_spatial_by_construction():
    # Collinear contacts are never in force closure (no force has a torque
    # about their line), whatever the cones.
    p = np.array([[[0, 0, 0], [1, 0, 0], [2, 0, 0]]], dtype=np.float64)
    n = np.array([[[0, 1, 0], [0, -1, 0], [0, 0, 1]]], dtype=np.float64)
    assert fcstudy.force_closure3d(p, n, 0.75).tolist() == [0]
    assert fcstudy.force_closure3d(p, n, 0.75, kernel="hull-exact", precision="exact").tolist() == [0]


BAD_SHAPES = [
    (np.zeros((3, 2)), np.zeros((3, 2)), 0.5, "points: expected shape (M, 3, 2)"),
    (np.zeros((1, 4, 2)), np.zeros((1, 4, 2)), 0.5, "points: expected shape (M, 3, 2)"),
    (np.zeros((1, 3, 3)), np.zeros((1, 3, 3)), 0.5, "points: expected shape (M, 3, 2)"),
    (np.zeros((2, 3, 2)), np.ones((1, 3, 2)), 0.5, "normals: expected the shape of points"),
    (np.zeros((2, 3, 2)), np.ones((2, 3, 2)), np.ones(3), "mu: expected a scalar, shape (2,) or (2, 3)"),
    (np.zeros((2, 3, 2)), np.ones((2, 3, 2)), np.ones((2, 2)), "mu: expected a scalar"),
    ([[1, 2]], np.ones((1, 3, 2)), 0.5, "points: expected shape"),
]


@pytest.mark.parametrize("p,n,mu,message", BAD_SHAPES)
def test_bad_shapes(p, n, mu, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        fcstudy.force_closure(p, n, mu)


def with_value(array, index, value, dtype=None):
    a = np.array(array, dtype=dtype if dtype else np.asarray(array).dtype)
    a[index] = value
    return a


P, N = two_grasps()
BAD_VALUES = [
    (with_value(P, (1, 2, 0), np.nan), N, 0.5, ValueError, r"points\[1, 2, 0\] is NaN"),
    (P, with_value(N, (0, 1, 1), np.inf), 0.5, ValueError, r"normals\[0, 1, 1\] is infinite"),
    (P, N, np.array([0.5, -np.inf]), ValueError, r"mu\[1\] is infinite"),
    (P, N, float("nan"), ValueError, r"mu is NaN"),
    (P, N, 0.0, ValueError, r"mu: mu must be > 0, got 0"),
    (P, N, np.array([[0.5, 0.5, 0.5], [0.5, -1, 0.5]]), ValueError, r"mu\[1, 1\]: mu must be > 0, got -1"),
    (P, with_value(N, (1, 2), 0.0), 0.5, ValueError, r"normals\[1, 2\]: zero normal \(grasp 1, contact 3\)"),
    (with_value(P, (0, 0, 0), "1/0", object), N, 0.5, ValueError, r"points\[0, 0, 0\]: bad number string '1/0'"),
    (with_value(P, (0, 0, 0), "nan", object), N, 0.5, ValueError, r"points\[0, 0, 0\]: bad number string"),
    (with_value(P, (0, 0, 1), "abc", object), N, 0.5, ValueError, r"bad number string 'abc'"),
    (with_value(P, (0, 0, 1), float("inf"), object), N, 0.5, ValueError, r"points\[0, 0, 1\] is infinite"),
    (with_value(P, (0, 0, 1), None, object), N, 0.5, TypeError, r"points\[0, 0, 1\]: expected a float, int, fractions.Fraction or str, got NoneType"),
    (with_value(P, (0, 0, 1), [1], object), N, 0.5, TypeError, r"got list"),
    (with_value(P, (0, 0, 1), True, object), N, 0.5, TypeError, r"a bool is not a number"),
    (P.astype(bool), N, 0.5, TypeError, r"points: unsupported dtype bool"),
    (P.astype(complex), N, 0.5, TypeError, r"points: unsupported dtype complex128"),
    (P.astype(np.longdouble), N, 0.5, TypeError, r"points: unsupported dtype long double"),
    (P, N.astype("S8"), 0.5, TypeError, r"normals: unsupported dtype"),
    (P, N, np.longdouble(0.5), TypeError, r"mu: unsupported dtype long double"),
    (P, N, None, TypeError, r"mu: expected a float"),
    ("points", N, 0.5, ValueError, r"points: bad number string .points.: not a number"),
    (7.0, N, 0.5, ValueError, r"points: expected shape \(M, 3, 2\) \(M grasps of 3 contacts\), got \(\)"),
]


@pytest.mark.parametrize("p,n,mu,error,message", BAD_VALUES)
def test_bad_values(p, n, mu, error, message):
    with pytest.raises(error, match=message):
        fcstudy.force_closure(p, n, mu)


@pytest.mark.parametrize("kwargs,message", [
    (dict(kernel="nope"), "kernel"),
    (dict(precision="quad"), "precision"),
    (dict(precision="mpfr:1"), "precision"),
    (dict(kernel="liu", precision="exact"), "liu"),
    (dict(kernel="ns", epsilon=1e-3), "epsilon applies to the zc kernel only"),
    (dict(kernel="zc", precision="double", epsilon=-1.0), "epsilon must be"),
])
def test_bad_kernel_choices(kwargs, message):
    with pytest.raises(ValueError, match=message):
        fcstudy.force_closure(P, N, 0.5, **kwargs)


def test_bad_spatial_choices():
    p = np.zeros((1, 3, 3))
    n = np.ones((1, 3, 3))
    with pytest.raises(ValueError, match="facets"):
        fcstudy.force_closure3d(p, n, 0.5, kernel="zc", precision="double", facets=2)
    with pytest.raises(ValueError, match=r"points: expected shape \(M, 3, 3\)"):
        fcstudy.force_closure3d(P, N, 0.5)
    with pytest.raises(ValueError, match="zero normal"):
        fcstudy.force_closure3d(p, np.zeros((1, 3, 3)), 0.5)
    with pytest.raises(ValueError, match="3D kernel"):
        fcstudy.force_closure3d(p, n, 0.5, kernel="llc")
