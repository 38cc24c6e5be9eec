// Grasps given as NumPy arrays, the Python module's input: points and inward
// normals of shape (M, 3, D) (D = 2 planar, 3 spatial) and mu as a scalar, a
// mu per grasp (M,) or a mu per contact (M, 3). The shapes are checked and
// every contact validated as the corpus readers validate a line (a zero
// normal, mu <= 0; docs/input.md, "Bad input") before any kernel runs, so
// a bad grasp is an exception naming its index, never a verdict.
#pragma once

#include <pybind11/pybind11.h>

#include <cstddef>

#include "corpus/3d/grasp3.hpp"
#include "corpus/grasp.hpp"
#include "number_array.hpp"

namespace fc::python {

class GraspArrays {
 public:
  // Throws ValueError for a bad shape or contact, TypeError for a bad dtype.
  GraspArrays(pybind11::handle points, pybind11::handle normals, pybind11::handle mu, int dim);

  std::size_t size() const { return m_; }
  // Grasp i exactly. Thread-safe; needs no GIL.
  Grasp planar(std::size_t i) const;
  Grasp3 spatial(std::size_t i) const;

 private:
  std::size_t mu_index(std::size_t i, int contact) const;

  NumberArray points_, normals_, mu_;
  int dim_;
  std::size_t m_ = 0;
  enum class MuShape { Scalar, PerGrasp, PerContact } mu_shape_ = MuShape::Scalar;
};

}  // namespace fc::python
