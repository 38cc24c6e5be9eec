// The Python module's readers and writers of `.grasps` and `.grasps3` files
// (docs/input.md): the corpus layer's own readers and writers, with grasps
// as NumPy arrays. Reading gives a dict of points (M, 3, D), normals
// (M, 3, D), mu (M, 3) (a mu per contact), expected (M,) int8 (-1 where a
// line states none) and line (M,) (the 1-based line numbers) for the
// three-contact lines, and under "n" a dict {N: the same dict of (K, N, 2)
// arrays} for the `n` lines (docs/input.md, "N planar contacts"); with exact=True
// the numbers are object arrays of fractions.Fraction, else float64 arrays
// of the nearest doubles. A bad file raises ValueError with every
// `file:line: reason`, one a line.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace fc::python {

// Whether a path names a spatial file (ends in .grasps3).
bool is_spatial_path(const std::string& path);

pybind11::dict read_grasp_file(const std::string& path, bool exact);

// Writes the grasps atomically (support/durable_file.hpp); the arrays are
// validated as force_closure validates them. `expected`: None or (M,) of 0/1
// (-1 for none). Planar arrays of N != 3 contacts, or of any N with
// `n_lines`, become `n` lines (mu >= 0); others three-contact lines.
void write_grasp_file(const std::string& path, pybind11::handle points, pybind11::handle normals,
                      pybind11::handle mu, pybind11::handle expected, bool n_lines);

}  // namespace fc::python
