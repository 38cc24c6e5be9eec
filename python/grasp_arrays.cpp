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

std::optional<std::size_t> contacts_of(py::handle points) {
  static const py::handle numpy = py::module_::import("numpy").release();
  const py::tuple shape = numpy.attr("shape")(points);
  if (shape.size() != 3) return std::nullopt;
  return shape[1].cast<std::size_t>();
}

GraspArrays::GraspArrays(py::handle points, py::handle normals, py::handle mu, int dim, bool any_contacts)
    : points_(points, "points"), normals_(normals, "normals"), mu_(mu, "mu"), dim_(dim) {
  const auto& ps = points_.shape();
  if (any_contacts) {
    if (ps.size() != 3 || ps[1] < static_cast<py::ssize_t>(kMinContactsN) ||
        ps[1] > static_cast<py::ssize_t>(kMaxContactsN) || ps[2] != dim)
      throw py::value_error("points: expected shape (M, N, " + std::to_string(dim) + ") (M grasps of N contacts, N " +
                            std::to_string(kMinContactsN) + " to " + std::to_string(kMaxContactsN) + "), got " +
                            shape_text(ps));
  } else if (ps.size() != 3 || ps[1] != 3 || ps[2] != dim) {
    throw py::value_error("points: expected shape (M, 3, " + std::to_string(dim) + ") (M grasps of 3 contacts), got " +
                          shape_text(ps));
  }
  if (normals_.shape() != ps)
    throw py::value_error("normals: expected the shape of points " + shape_text(ps) + ", got " +
                          shape_text(normals_.shape()));
  m_ = static_cast<std::size_t>(ps[0]);
  n_ = static_cast<std::size_t>(ps[1]);
  const std::string n_text = std::to_string(n_);
  const auto& ms = mu_.shape();
  if (ms.empty()) mu_shape_ = MuShape::Scalar;
  else if (ms.size() == 1 && static_cast<std::size_t>(ms[0]) == m_) mu_shape_ = MuShape::PerGrasp;
  else if (ms.size() == 2 && static_cast<std::size_t>(ms[0]) == m_ && ms[1] == ps[1]) mu_shape_ = MuShape::PerContact;
  else
    throw py::value_error("mu: expected a scalar, shape (" + std::to_string(m_) + ",) or (" + std::to_string(m_) +
                          ", " + n_text + "), got " + shape_text(ms));

  // An N-contact grasp may have frictionless contacts (mu = 0); a
  // three-contact one has a cone at every contact.
  const int least_sign = any_contacts ? 0 : 1;
  for (std::size_t e = 0; e < mu_.size(); ++e)
    if (mu_.sign_at(e) < least_sign)
      throw py::value_error(mu_.where(e) + (any_contacts ? ": mu must be >= 0, got " : ": mu must be > 0, got ") +
                            format_rational(mu_.at(e)));
  for (std::size_t i = 0; i < m_; ++i)
    for (std::size_t c = 0; c < n_; ++c) {
      bool zero = true;
      for (int k = 0; k < dim; ++k) zero = zero && normals_.sign_at(flat(i, c, k)) == 0;
      if (zero)
        throw py::value_error("normals[" + std::to_string(i) + ", " + std::to_string(c) + "]: zero normal (grasp " +
                              std::to_string(i) + ", contact " + std::to_string(c + 1) + ")");
    }
}

std::size_t GraspArrays::mu_index(std::size_t i, std::size_t contact) const {
  switch (mu_shape_) {
    case MuShape::Scalar: return 0;
    case MuShape::PerGrasp: return i;
    case MuShape::PerContact: break;
  }
  return i * n_ + contact;
}

Grasp GraspArrays::planar(std::size_t i) const {
  Grasp g;
  for (std::size_t c = 0; c < 3; ++c)
    g.contacts[c] = Contact::with_normal(points_.at(flat(i, c, 0)), points_.at(flat(i, c, 1)),
                                         normals_.at(flat(i, c, 0)), normals_.at(flat(i, c, 1)),
                                         mu_.at(mu_index(i, c)));
  return g;
}

NGrasp GraspArrays::many(std::size_t i) const {
  NGrasp g;
  g.contacts.reserve(n_);
  for (std::size_t c = 0; c < n_; ++c)
    g.contacts.push_back(Contact::with_normal(points_.at(flat(i, c, 0)), points_.at(flat(i, c, 1)),
                                              normals_.at(flat(i, c, 0)), normals_.at(flat(i, c, 1)),
                                              mu_.at(mu_index(i, c))));
  return g;
}

void GraspArrays::many(std::size_t i, NGrasp& out) const {
  out.expected.reset();
  out.contacts.resize(n_);
  for (std::size_t c = 0; c < n_; ++c) {
    Contact& k = out.contacts[c];
    k.form = Contact::Form::Normal;
    points_.assign_at(flat(i, c, 0), k.x);
    points_.assign_at(flat(i, c, 1), k.y);
    normals_.assign_at(flat(i, c, 0), k.nx);
    normals_.assign_at(flat(i, c, 1), k.ny);
    mu_.assign_at(mu_index(i, c), k.mu);
  }
}

Grasp3 GraspArrays::spatial(std::size_t i) const {
  Grasp3 g;
  for (std::size_t c = 0; c < 3; ++c)
    g.contacts[c] = Contact3::circular({points_.at(flat(i, c, 0)), points_.at(flat(i, c, 1)), points_.at(flat(i, c, 2))},
                                       {normals_.at(flat(i, c, 0)), normals_.at(flat(i, c, 1)), normals_.at(flat(i, c, 2))},
                                       mu_.at(mu_index(i, c)));
  return g;
}

}  // namespace fc::python
