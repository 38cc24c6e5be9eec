// One NumPy input of the Python module (points, normals or mu) as exact
// numbers (docs/input.md, "Numbers"): a float64 array means the exact binary
// value of each element and is kept as it is (read straight from its buffer,
// also with the GIL released); an object array holds Python floats, ints,
// fractions.Fraction or strings, each converted exactly once while the GIL is
// held (strings through corpus/rational_text.hpp). NaN and infinities are no
// numbers and are refused here, with the element's index, as are dtypes that
// do not state exact numbers (bool, complex, long double, bytes).
#pragma once

#include <gmpxx.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

namespace fc::python {

class NumberArray {
 public:
  // `name` ("points", "mu") is the argument the messages name. Throws
  // TypeError (pybind11::type_error) for a dtype or an element that is no
  // number, ValueError (pybind11::value_error) for NaN, an infinity or a bad
  // number string.
  NumberArray(pybind11::handle object, const char* name);

  const std::vector<pybind11::ssize_t>& shape() const { return shape_; }
  std::size_t size() const { return size_; }
  bool is_double() const { return doubles_ != nullptr; }
  // Element `flat` (C order), exactly. Thread-safe; needs no GIL.
  mpq_class at(std::size_t flat) const;
  // The same into `out`, reusing its memory (a float64 element: mpq_set_d,
  // exact, and no allocation once out has held a number of that size).
  void assign_at(std::size_t flat, mpq_class& out) const;
  int sign_at(std::size_t flat) const;
  // Element `flat` of a float64 array (is_double()), as it is.
  double double_at(std::size_t flat) const { return doubles_[flat]; }
  // "points[4, 2, 1]": the element `flat` as the messages name it.
  std::string where(std::size_t flat) const;

 private:
  std::string name_;
  std::vector<pybind11::ssize_t> shape_;
  std::size_t size_ = 0;
  pybind11::array keep_;            // owns the float64 buffer
  const double* doubles_ = nullptr;
  std::vector<mpq_class> exact_;    // object input, converted
};

// Converts one Python number (float, int, fractions.Fraction, str, or a NumPy
// scalar of these kinds) exactly; `where` names it in messages.
mpq_class exact_number(pybind11::handle x, const std::string& where);

// A Python fractions.Fraction of the exact value.
pybind11::object to_fraction(const mpq_class& q);

}  // namespace fc::python
