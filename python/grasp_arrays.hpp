// Grasps given as NumPy arrays, the Python module's input: points and inward
// normals of shape (M, N, D) (D = 2 planar, 3 spatial) and mu as a scalar, a
// mu per grasp (M,) or a mu per contact (M, N). Three-contact grasps have
// N = 3 and mu > 0; planar N-contact grasps (corpus/n/n_grasp.hpp) any N
// from kMinContactsN to kMaxContactsN and mu >= 0 (mu = 0: a frictionless
// contact). The shapes are checked and every contact validated as the corpus
// readers validate a line (a zero normal, a negative mu; docs/input.md, "Bad
// input") before any kernel runs, so a bad grasp is an exception naming its
// index, never a verdict.
#pragma once

#include <pybind11/pybind11.h>

#include <cstddef>
#include <optional>

#include "corpus/3d/grasp3.hpp"
#include "corpus/grasp.hpp"
#include "corpus/n/n_grasp.hpp"
#include "number_array.hpp"

namespace fc::python {

// N of points of shape (M, N, D), without converting them; nullopt for any
// other shape (the GraspArrays constructor then names what is wrong).
std::optional<std::size_t> contacts_of(pybind11::handle points);

class GraspArrays {
 public:
  // Three contacts (N = 3, mu > 0) unless `any_contacts` (planar only; any N,
  // mu >= 0). Throws ValueError for a bad shape or contact, TypeError for a
  // bad dtype.
  GraspArrays(pybind11::handle points, pybind11::handle normals, pybind11::handle mu, int dim,
              bool any_contacts = false);

  std::size_t size() const { return m_; }
  std::size_t contacts() const { return n_; }
  // Grasp i exactly. Thread-safe; needs no GIL.
  Grasp planar(std::size_t i) const;
  Grasp3 spatial(std::size_t i) const;
  NGrasp many(std::size_t i) const;
  // Grasp i into `out`, reusing its numbers' memory: a loop that keeps one
  // NGrasp a thread converts float64 arrays with no allocation per number.
  void many(std::size_t i, NGrasp& out) const;

  // Whether every number is a float64 (then the double accessors below give
  // the exact input, with no rational made).
  bool all_double() const { return points_.is_double() && normals_.is_double() && mu_.is_double(); }
  double point(std::size_t i, std::size_t contact, int k) const { return points_.double_at(flat(i, contact, k)); }
  double normal(std::size_t i, std::size_t contact, int k) const { return normals_.double_at(flat(i, contact, k)); }
  double mu(std::size_t i, std::size_t contact) const { return mu_.double_at(mu_index(i, contact)); }

 private:
  std::size_t flat(std::size_t i, std::size_t contact, int k) const {
    return (i * n_ + contact) * static_cast<std::size_t>(dim_) + static_cast<std::size_t>(k);
  }
  std::size_t mu_index(std::size_t i, std::size_t contact) const;

  NumberArray points_, normals_, mu_;
  int dim_;
  std::size_t n_ = 3;
  std::size_t m_ = 0;
  enum class MuShape { Scalar, PerGrasp, PerContact } mu_shape_ = MuShape::Scalar;
};

}  // namespace fc::python
