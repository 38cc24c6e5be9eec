# The float64 sample whose .grasps text (data/write_grasps_sample.grasps) was
# written by write_grasps before it took float64 arrays straight from the
# doubles (each number then went through an exact rational): plain and `mus`
# lines, integers, huge and tiny (subnormal) magnitudes, negative zero,
# stated and unstated verdicts. Fixed seed: the file is a constant.
import numpy as np


def sample_arrays(m=120):
    r = np.random.default_rng(20261216)
    angles = r.uniform(0, 2 * np.pi, size=(m, 3))
    scale = 2.0 ** r.integers(-1074, 1000, size=(m, 1, 1)).astype(float)
    points = np.stack([np.cos(angles), np.sin(angles)], axis=-1) * np.where(r.random((m, 1, 1)) < 0.5, 1.0, 100.0)
    points[: m // 4] *= scale[: m // 4]
    points[m // 4 : m // 2] = np.round(points[m // 4 : m // 2] * 1e6)  # integers
    points[0, 0] = [-0.0, 5e-324]
    normals = -points + r.uniform(-0.5, 0.5, size=points.shape)
    normals[1, 1] = [1e308, -3.0]
    mu = np.where(r.random((m, 1)) < 0.5, 1120 / 6351, r.uniform(0.01, 2, size=(m, 3)))  # shared or per contact
    expected = r.integers(-1, 2, size=m)
    return points, normals, mu, expected
