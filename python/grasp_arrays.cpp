#include "grasp_arrays.hpp"

#include <string>

#include "corpus/rational_text.hpp"

namespace py = pybind11;

namespace fc::python {

namespace {

std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string out = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) out += (k ? ", " : "") + std::to_string(shape[k]);
  return out + (shape.size() == 1 ? ",)" : ")");
}

}  // namespace

GraspArrays::GraspArrays(py::handle points, py::handle normals, py::handle mu, int dim)
    : points_(points, "points"), normals_(normals, "normals"), mu_(mu, "mu"), dim_(dim) {
  const std::string want = "(M, 3, " + std::to_string(dim) + ")";
  const auto& ps = points_.shape();
  if (ps.size() != 3 || ps[1] != 3 || ps[2] != dim)
    throw py::value_error("points: expected shape " + want + " (M grasps of 3 contacts), got " + shape_text(ps));
  if (normals_.shape() != ps)
    throw py::value_error("normals: expected the shape of points " + shape_text(ps) + ", got " +
                          shape_text(normals_.shape()));
  m_ = static_cast<std::size_t>(ps[0]);
  const auto& ms = mu_.shape();
  if (ms.empty()) mu_shape_ = MuShape::Scalar;
  else if (ms.size() == 1 && static_cast<std::size_t>(ms[0]) == m_) mu_shape_ = MuShape::PerGrasp;
  else if (ms.size() == 2 && static_cast<std::size_t>(ms[0]) == m_ && ms[1] == 3) mu_shape_ = MuShape::PerContact;
  else
    throw py::value_error("mu: expected a scalar, shape (" + std::to_string(m_) + ",) or (" + std::to_string(m_) +
                          ", 3), got " + shape_text(ms));

  for (std::size_t flat = 0; flat < mu_.size(); ++flat)
    if (mu_.sign_at(flat) <= 0)
      throw py::value_error(mu_.where(flat) + ": mu must be > 0, got " + format_rational(mu_.at(flat)));
  for (std::size_t i = 0; i < m_; ++i)
    for (int c = 0; c < 3; ++c) {
      const std::size_t base = (i * 3 + static_cast<std::size_t>(c)) * static_cast<std::size_t>(dim);
      bool zero = true;
      for (int k = 0; k < dim; ++k) zero = zero && normals_.sign_at(base + static_cast<std::size_t>(k)) == 0;
      if (zero)
        throw py::value_error("normals[" + std::to_string(i) + ", " + std::to_string(c) +
                              "]: zero normal (grasp " + std::to_string(i) + ", contact " +
                              std::to_string(c + 1) + ")");
    }
}

std::size_t GraspArrays::mu_index(std::size_t i, int contact) const {
  switch (mu_shape_) {
    case MuShape::Scalar: return 0;
    case MuShape::PerGrasp: return i;
    case MuShape::PerContact: break;
  }
  return i * 3 + static_cast<std::size_t>(contact);
}

Grasp GraspArrays::planar(std::size_t i) const {
  Grasp g;
  for (int c = 0; c < 3; ++c) {
    const std::size_t b = (i * 3 + static_cast<std::size_t>(c)) * 2;
    g.contacts[c] = Contact::with_normal(points_.at(b), points_.at(b + 1), normals_.at(b), normals_.at(b + 1),
                                         mu_.at(mu_index(i, c)));
  }
  return g;
}

Grasp3 GraspArrays::spatial(std::size_t i) const {
  Grasp3 g;
  for (int c = 0; c < 3; ++c) {
    const std::size_t b = (i * 3 + static_cast<std::size_t>(c)) * 3;
    g.contacts[c] = Contact3::circular({points_.at(b), points_.at(b + 1), points_.at(b + 2)},
                                       {normals_.at(b), normals_.at(b + 1), normals_.at(b + 2)},
                                       mu_.at(mu_index(i, c)));
  }
  return g;
}

}  // namespace fc::python
