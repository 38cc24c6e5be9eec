#include "number_array.hpp"

#include <cmath>
#include <string>

#include "corpus/rational_text.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace fc::python {

namespace {

// A Python int exactly, through base 16: Python caps the decimal conversion
// of large ints (sys.set_int_max_str_digits), never the power-of-two bases.
mpz_class exact_integer(py::handle x) {
  py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(x.ptr()));
  if (!index) throw py::error_already_set();
  py::object hex = py::reinterpret_steal<py::object>(PyNumber_ToBase(index.ptr(), 16));
  if (!hex) throw py::error_already_set();
  std::string text = hex.cast<std::string>();  // "0x1f" or "-0x1f"
  const bool negative = !text.empty() && text[0] == '-';
  mpz_class z(text.substr(negative ? 3 : 2), 16);
  return negative ? mpz_class(-z) : z;
}

py::object python_integer(const mpz_class& z) {
  const std::string hex = z.get_str(16);
  PyObject* out = PyLong_FromString(hex.c_str(), nullptr, 16);
  if (!out) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(out);
}

mpq_class exact_double(double d, const std::string& where) {
  if (std::isnan(d)) throw py::value_error(where + " is NaN: not a number");
  if (std::isinf(d)) throw py::value_error(where + " is infinite: not a number");
  mpq_class q;
  mpq_set_d(q.get_mpq_t(), d);  // exact: every finite double is a dyadic rational
  return q;
}

std::string type_name(py::handle x) { return py::str(py::type::handle_of(x).attr("__name__")).cast<std::string>(); }

}  // namespace

mpq_class exact_number(py::handle x, const std::string& where) {
  if (PyBool_Check(x.ptr())) throw py::type_error(where + ": a bool is not a number here");
  if (PyFloat_Check(x.ptr())) return exact_double(PyFloat_AS_DOUBLE(x.ptr()), where);
  if (PyLong_Check(x.ptr())) return mpq_class(exact_integer(x));
  if (PyUnicode_Check(x.ptr())) {
    std::string why;
    std::optional<mpq_class> q = parse_rational(x.cast<std::string>(), &why);
    if (!q) throw py::value_error(where + ": bad number string " + py::repr(x).cast<std::string>() + ": " + why);
    return *q;
  }
  static const py::handle fraction = py::object(py::module_::import("fractions").attr("Fraction")).release();
  if (py::isinstance(x, fraction)) {
    mpq_class q(exact_integer(x.attr("numerator")), exact_integer(x.attr("denominator")));
    q.canonicalize();
    return q;
  }
  static const py::handle numpy = py::module_::import("numpy").release();
  if (py::isinstance(x, numpy.attr("integer"))) return mpq_class(exact_integer(x));
  if (py::isinstance(x, numpy.attr("floating"))) {
    if (x.attr("dtype").attr("itemsize").cast<int>() > 8)
      throw py::type_error(where + ": a long double is not converted (pass float64 or exact numbers)");
    return exact_double(x.cast<double>(), where);  // float16/32 widen to double exactly
  }
  throw py::type_error(where + ": expected a float, int, fractions.Fraction or str, got " + type_name(x));
}

py::object to_fraction(const mpq_class& q) {
  static const py::handle fraction = py::object(py::module_::import("fractions").attr("Fraction")).release();
  return fraction(python_integer(q.get_num()), python_integer(q.get_den()));
}

NumberArray::NumberArray(py::handle object, const char* name) : name_(name) {
  static const py::handle numpy = py::module_::import("numpy").release();
  py::array a = numpy.attr("asarray")(object);
  const char kind = a.dtype().kind();
  const auto itemsize = a.dtype().itemsize();
  if (kind == 'f' && itemsize <= 8) {
    keep_ = numpy.attr("asarray")(a, "dtype"_a = "float64", "order"_a = "C");
  } else if (kind == 'O' || kind == 'i' || kind == 'u' || kind == 'U') {
    // Integers may exceed 2^53 and strings need parsing: element by element.
    // (asarray, not ascontiguousarray, which makes a 0-d array 1-d.)
    a = numpy.attr("asarray")(a, "dtype"_a = "object", "order"_a = "C");
  } else {
    std::string why = kind == 'f' ? "long double (pass float64 or exact numbers)"
                                  : py::str(a.dtype()).cast<std::string>();
    throw py::type_error(std::string(name) + ": unsupported dtype " + why +
                         "; pass float64 arrays, or object arrays of fractions.Fraction, int or str");
  }
  const bool binary = kind == 'f';
  const py::array& held = binary ? keep_ : a;
  shape_.assign(held.shape(), held.shape() + held.ndim());
  size_ = static_cast<std::size_t>(held.size());
  if (binary) {
    doubles_ = static_cast<const double*>(keep_.data());
    for (std::size_t i = 0; i < size_; ++i)
      if (!std::isfinite(doubles_[i])) exact_double(doubles_[i], where(i));  // throws with the index
    return;
  }
  PyObject* const* items = static_cast<PyObject* const*>(a.data());
  exact_.reserve(size_);
  for (std::size_t i = 0; i < size_; ++i) exact_.push_back(exact_number(py::handle(items[i]), where(i)));
}

mpq_class NumberArray::at(std::size_t flat) const {
  if (doubles_) {
    mpq_class q;
    mpq_set_d(q.get_mpq_t(), doubles_[flat]);
    return q;
  }
  return exact_[flat];
}

void NumberArray::assign_at(std::size_t flat, mpq_class& out) const {
  if (doubles_) mpq_set_d(out.get_mpq_t(), doubles_[flat]);
  else out = exact_[flat];
}

int NumberArray::sign_at(std::size_t flat) const {
  if (doubles_) return (doubles_[flat] > 0) - (doubles_[flat] < 0);
  return sgn(exact_[flat]);
}

std::string NumberArray::where(std::size_t flat) const {
  if (shape_.empty()) return name_;
  std::vector<std::size_t> index(shape_.size());
  for (std::size_t k = shape_.size(); k-- > 0;) {
    index[k] = flat % static_cast<std::size_t>(shape_[k]);
    flat /= static_cast<std::size_t>(shape_[k]);
  }
  std::string out = name_ + "[";
  for (std::size_t k = 0; k < index.size(); ++k) out += (k ? ", " : "") + std::to_string(index[k]);
  return out + "]";
}

}  // namespace fc::python
