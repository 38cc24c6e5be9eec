#include "grasp_files.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

#include "corpus/3d/grasps3_io.hpp"
#include "corpus/grasps_io.hpp"
#include "corpus/rational_text.hpp"
#include "grasp_arrays.hpp"
#include "number_array.hpp"
#include "predicates/number_types.hpp"
#include "support/durable_file.hpp"
#include "support/parallel.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace fc::python {

namespace {

// The numbers of one output array, in C order, exactly; turned into an object
// array of Fractions or a float64 array of the nearest doubles.
struct Column {
  std::vector<mpq_class> values;
  std::vector<std::size_t> lines;  // the line of each value, for messages
};

py::array to_array(const Column& c, std::vector<py::ssize_t> shape, bool exact, const std::string& path) {
  if (exact) {
    py::list items;
    for (const mpq_class& q : c.values) items.append(to_fraction(q));
    py::array flat = py::module_::import("numpy").attr("array")(items, "dtype"_a = "object");
    return flat.attr("reshape")(py::tuple(py::cast(shape)));
  }
  py::array_t<double> out(shape);
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    d[i] = nearest_double(c.values[i]);
    if (!std::isfinite(d[i]))
      throw py::value_error(path + ":" + std::to_string(c.lines[i]) + ": " + format_rational(c.values[i]).substr(0, 40) +
                            " is beyond the doubles (read it with exact=True)");
  }
  return std::move(out);
}

template <class Result>
void raise_if_bad(const Result& r) {
  if (r.ok()) return;
  std::string message;
  for (const ReadError& e : r.errors) message += (message.empty() ? "" : "\n") + e.message();
  throw py::value_error(message);
}

void open_or_raise(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) {
    errno = errno ? errno : ENOENT;
    PyErr_SetFromErrnoWithFilename(PyExc_OSError, path.c_str());
    throw py::error_already_set();
  }
}

// The `n` lines of one N, gathered as the three-contact lines are.
struct NGroup {
  Column points, normals, mu;
  std::vector<std::int8_t> expected;
  std::vector<std::int64_t> lines;
};

void add_contact(Column& points, Column& normals, Column& mu, const Contact& c, const GraspLine& l,
                 const std::string& path) {
  if (c.form != Contact::Form::Normal)
    throw py::value_error(path + ":" + std::to_string(l.line_number) +
                          ": a cone line has no normal and mu; read_grasps reads plain, mus and n lines");
  points.values.push_back(c.x), points.values.push_back(c.y);
  normals.values.push_back(c.nx), normals.values.push_back(c.ny);
  mu.values.push_back(c.mu);
  for (int k = 0; k < 2; ++k) points.lines.push_back(l.line_number), normals.lines.push_back(l.line_number);
  mu.lines.push_back(l.line_number);
}

py::dict grasp_dict(py::array points, py::array normals, py::array mu, const std::vector<std::int8_t>& expected,
                    const std::vector<std::int64_t>& lines) {
  const auto m = static_cast<py::ssize_t>(lines.size());
  py::array_t<std::int8_t> e(m);
  std::copy(expected.begin(), expected.end(), e.mutable_data());
  py::array_t<std::int64_t> n(m);
  std::copy(lines.begin(), lines.end(), n.mutable_data());
  return py::dict("points"_a = points, "normals"_a = normals, "mu"_a = mu, "expected"_a = e, "line"_a = n);
}

}  // namespace

bool is_spatial_path(const std::string& path) {
  const std::string ext = ".grasps3";
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

py::dict read_grasp_file(const std::string& path, bool exact) {
  open_or_raise(path);
  const bool spatial = is_spatial_path(path);
  const py::ssize_t dim = spatial ? 3 : 2;
  Column points, normals, mu;
  std::vector<std::int8_t> expected;
  std::vector<std::int64_t> lines;
  py::dict n_lines;  // N -> the `n` lines of N contacts
  auto add = [](Column& col, const mpq_class& q, std::size_t line) {
    col.values.push_back(q);
    col.lines.push_back(line);
  };
  auto finish = [&](std::size_t line, const std::optional<bool>& e) {
    expected.push_back(e ? static_cast<std::int8_t>(*e) : std::int8_t{-1});
    lines.push_back(static_cast<std::int64_t>(line));
  };
  if (spatial) {
    const ReadResult3 r = read_grasps3_file(path);
    raise_if_bad(r);
    for (const Grasp3Line& l : r.grasps) {
      for (const Contact3& c : l.grasp.contacts) {
        if (c.form != Contact3::Form::Circular)
          throw py::value_error(path + ":" + std::to_string(l.line_number) +
                                ": a polyhedral (edges) line has no normal and mu; read_grasps reads circular lines");
        for (int k = 0; k < 3; ++k) add(points, c.p[k], l.line_number), add(normals, c.n[k], l.line_number);
        add(mu, c.mu, l.line_number);
      }
      finish(l.line_number, l.grasp.expected);
    }
  } else {
    const ReadResult r = read_grasps_file(path);
    raise_if_bad(r);
    std::map<std::size_t, NGroup> many;
    for (const GraspLine& l : r.grasps) {
      if (l.grasp.many) {
        NGroup& group = many[l.grasp.many->contacts.size()];
        for (const Contact& c : l.grasp.many->contacts) add_contact(group.points, group.normals, group.mu, c, l, path);
        group.expected.push_back(l.grasp.many->expected ? static_cast<std::int8_t>(*l.grasp.many->expected)
                                                        : std::int8_t{-1});
        group.lines.push_back(static_cast<std::int64_t>(l.line_number));
        continue;
      }
      for (const Contact& c : l.grasp.contacts) add_contact(points, normals, mu, c, l, path);
      finish(l.line_number, l.grasp.expected);
    }
    for (const auto& [n, group] : many) {
      const auto k = static_cast<py::ssize_t>(group.lines.size()), c = static_cast<py::ssize_t>(n);
      n_lines[py::int_(n)] = grasp_dict(to_array(group.points, {k, c, 2}, exact, path),
                                        to_array(group.normals, {k, c, 2}, exact, path),
                                        to_array(group.mu, {k, c}, exact, path), group.expected, group.lines);
    }
  }
  const py::ssize_t m = static_cast<py::ssize_t>(lines.size());
  py::dict out = grasp_dict(to_array(points, {m, 3, dim}, exact, path), to_array(normals, {m, 3, dim}, exact, path),
                            to_array(mu, {m, 3}, exact, path), expected, lines);
  out["n"] = n_lines;
  return out;
}

void write_grasp_file(const std::string& path, py::handle points, py::handle normals, py::handle mu,
                      py::handle expected, bool n_lines) {
  const bool spatial = is_spatial_path(path);
  if (spatial && n_lines) throw py::value_error("n_lines: a .grasps3 file has no n lines (planar grasps only)");
  const std::optional<std::size_t> contacts = contacts_of(points);
  const bool many = !spatial && (n_lines || (contacts && *contacts != 3));
  const GraspArrays arrays(points, normals, mu, spatial ? 3 : 2, many);
  std::vector<std::optional<bool>> verdicts(arrays.size());
  if (!expected.is_none()) {
    py::array_t<std::int64_t> e = py::module_::import("numpy").attr("asarray")(expected, "dtype"_a = "int64");
    if (e.ndim() != 1 || static_cast<std::size_t>(e.shape(0)) != arrays.size())
      throw py::value_error("expected: shape (" + std::to_string(arrays.size()) + ",) of 0, 1 or -1 (none) wanted");
    for (std::size_t i = 0; i < arrays.size(); ++i) {
      const std::int64_t v = e.at(static_cast<py::ssize_t>(i));
      if (v < -1 || v > 1) throw py::value_error("expected[" + std::to_string(i) + "] must be 0, 1 or -1, got " + std::to_string(v));
      if (v >= 0) verdicts[i] = v == 1;
    }
  }
  std::string text;
  if (spatial) {
    std::ostringstream out;
    std::vector<Grasp3> gs;
    for (std::size_t i = 0; i < arrays.size(); ++i) gs.push_back(arrays.spatial(i)), gs.back().expected = verdicts[i];
    write_grasps3(out, gs);  // throws std::invalid_argument (ValueError) for mus a line cannot state
    text = out.str();
  } else if (!many && arrays.all_double()) {
    // float64 three-contact arrays: the lines straight from the doubles
    // (append_grasp_line, the same text as the exact route below).
    // In chunks on every core with the GIL released, joined in order.
    constexpr std::size_t kChunk = 16384;
    const std::size_t m = arrays.size(), chunks = (m + kChunk - 1) / kChunk;
    std::vector<std::string> parts(chunks);
    {
      py::gil_scoped_release release;
      parallel_sum(chunks, 0, [&](std::size_t k) -> std::uint64_t {
        std::string& part = parts[k];
        const std::size_t end = std::min(m, (k + 1) * kChunk);
        part.reserve((end - k * kChunk) * 300);
        DoubleContacts g;
        for (std::size_t i = k * kChunk; i < end; ++i) {
          for (std::size_t c = 0; c < 3; ++c)
            g[c] = {arrays.point(i, c, 0), arrays.point(i, c, 1), arrays.normal(i, c, 0), arrays.normal(i, c, 1),
                    arrays.mu(i, c)};
          append_grasp_line(part, g, verdicts[i]);
        }
        return 0;
      });
      std::size_t size = 0;
      for (const std::string& part : parts) size += part.size();
      text.reserve(size);
      for (std::string& part : parts) text += part, std::string().swap(part);
    }
  } else {
    // Line by line: a vector of every exact grasp would cost about 1 KB a
    // grasp (a GB at 10^6 grasps), most of the old writer's time.
    std::ostringstream out;
    Grasp g;
    for (std::size_t i = 0; i < arrays.size(); ++i) {
      if (many) {
        auto n = std::make_shared<NGrasp>();
        arrays.many(i, *n);
        n->expected = verdicts[i];
        g.many = std::move(n);
      } else {
        g = arrays.planar(i);
      }
      g.expected = verdicts[i];
      write_grasp_line(out, g);
    }
    text = out.str();
  }
  try {
    write_file_atomically(path, text);
  } catch (const std::runtime_error& e) {
    PyErr_SetString(PyExc_OSError, e.what());  // the file system's fault, not the grasps'
    throw py::error_already_set();
  }
}

}  // namespace fc::python
