// The Python module `fcstudy`: force-closure verdicts over NumPy arrays, the
// corpus files, and the kernel catalogue, as thin bindings over the library
// (the command line's Classifier and Classifier3 do the work; N-contact
// grasps the N-contact catalogue's runners; float64 three-contact grasps the
// C++ batch API, batch_path.hpp). Large batches
// run with the GIL released on every core (support/parallel.hpp), one
// classifier a thread.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "batch_path.hpp"
#include "grasp_arrays.hpp"
#include "grasp_files.hpp"
#include "kernels/3d/registry3.hpp"
#include "kernels/n/registry_n.hpp"
#include "kernels/registry.hpp"
#include "predicates/config.hpp"
#include "support/parallel.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace fc::python {

namespace {

// Below this many grasps the threads' start costs more than they save.
constexpr std::size_t kParallelFrom = 256;

PrecisionChoice precision_of(const std::string& text) {
  std::string why;
  std::optional<PrecisionChoice> p = parse_precision(text, &why);
  if (!p) throw py::value_error("precision: " + why);
  return *p;
}

std::int8_t verdict_code(Verdict v) {
  return v == Verdict::ForceClosure ? 1 : v == Verdict::NotForceClosure ? 0 : -1;
}

// Classifies grasps 0..m-1 (grasp(i) builds one exactly), one classifier a
// thread, made by make() while the GIL is held (a bad kernel or precision
// raises before any work).
template <class Make, class GraspAt>
py::array_t<std::int8_t> classify_all(std::size_t m, int threads, Make make, GraspAt grasp) {
  py::array_t<std::int8_t> out(static_cast<py::ssize_t>(m));
  std::int8_t* verdicts = out.mutable_data();
  threads = m < kParallelFrom ? 1 : resolve_thread_count(threads);
  using Classifier = decltype(make());
  std::vector<Classifier> classifiers;
  classifiers.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) classifiers.push_back(make());
  {
    py::gil_scoped_release release;
    parallel_sum(m, threads, [&](std::size_t i) -> std::uint64_t {
      verdicts[i] = verdict_code(classifiers[static_cast<std::size_t>(omp_get_thread_num())].classify(grasp(i)));
      return 0;
    });
  }
  return out;
}

// An N-contact kernel bound to a precision, as classify_all wants it: the
// "grasp" is its index, converted into a grasp the classifier keeps, so that
// its numbers' memory serves grasp after grasp (float64 arrays: mpq_set_d
// with no allocation; NGrasp holds rationals, corpus/n/n_grasp.hpp).
struct NClassifier {
  NRunner run;
  const GraspArrays* arrays;
  NGrasp scratch;
  ClassifyStats stats;
  Verdict classify(std::size_t i) {
    arrays->many(i, scratch);
    return run(scratch, stats);
  }
};

// Which path an array takes (the docstring's rule): the three-contact one
// for a three-contact kernel on grasps of 3 contacts (or on arrays of no
// grasp shape at all, which it then refuses by name), the N-contact one for
// any other N and for an N-contact-only kernel.
bool takes_n_contact_path(py::handle points, const std::string& kernel) {
  const std::optional<std::size_t> n = contacts_of(points);
  if (!find_kernel(kernel)) return true;
  return n && *n != 3;
}

py::array_t<std::int8_t> force_closure_n(py::handle points, py::handle normals, py::handle mu,
                                         const std::string& kernel, const PrecisionChoice& p, int threads) {
  if (!find_n_kernel(kernel)) {
    if (!find_kernel(kernel)) (void)Classifier(kernel, p);  // unknown: names both catalogues
    throw py::value_error("points: expected shape (M, 3, 2): kernel '" + kernel + "' takes three contacts; grasps of " +
                          std::to_string(contacts_of(points).value_or(0)) +
                          " contacts need an N-contact kernel: " + names_of(n_kernel_catalog()));
  }
  (void)bind_n_kernel(kernel, p);  // a precision the kernel refuses, before the arrays are converted
  const GraspArrays arrays(points, normals, mu, 2, true);
  return classify_all(
      arrays.size(), threads, [&] { return NClassifier{bind_n_kernel(kernel, p), &arrays, {}, {}}; },
      [](std::size_t i) { return i; });
}

py::array_t<std::int8_t> force_closure(py::handle points, py::handle normals, py::handle mu,
                                       const std::string& kernel, const std::string& precision,
                                       std::optional<double> epsilon, int threads) {
  const PrecisionChoice p = precision_of(precision);
  KernelOptions options;
  if (epsilon) {
    if (kernel != "zc") throw py::value_error("epsilon applies to the zc kernel only");
    if (!(*epsilon > 0) || !std::isfinite(*epsilon)) throw py::value_error("epsilon must be a finite number > 0");
    options.zc_epsilon = *epsilon;
  }
  if (takes_n_contact_path(points, kernel)) return force_closure_n(points, normals, mu, kernel, p, threads);
  (void)Classifier(kernel, p, options);  // a bad kernel or precision before the arrays are converted
  const GraspArrays arrays(points, normals, mu, 2);
  if (arrays.all_double() && batch_takes(kernel, options)) {
    py::array_t<std::int8_t> out(static_cast<py::ssize_t>(arrays.size()));
    std::int8_t* verdicts = out.mutable_data();
    {
      py::gil_scoped_release release;
      batch_verdicts(arrays, kernel, p, arrays.size() < kParallelFrom ? 1 : threads, verdicts);
    }
    return out;
  }
  return classify_all(
      arrays.size(), threads, [&] { return Classifier(kernel, p, options); },
      [&](std::size_t i) { return arrays.planar(i); });
}

py::array_t<std::int8_t> force_closure3d(py::handle points, py::handle normals, py::handle mu,
                                         const std::string& kernel, const std::string& precision, int facets,
                                         int threads) {
  const PrecisionChoice p = precision_of(precision);
  Kernel3Options options;
  options.facets = facets;
  (void)Classifier3(kernel, p, options);
  const GraspArrays arrays(points, normals, mu, 3);
  return classify_all(
      arrays.size(), threads, [&] { return Classifier3(kernel, p, options); },
      [&](std::size_t i) { return arrays.spatial(i); });
}

// The benchmark's C++ reference (batch_path.hpp): the batch call alone.
py::tuple batch_seconds(py::handle points, py::handle normals, py::handle mu, const std::string& kernel,
                        const std::string& precision, int passes) {
  const PrecisionChoice p = precision_of(precision);
  (void)Classifier(kernel, p);
  const GraspArrays arrays(points, normals, mu, 2);
  if (!arrays.all_double()) throw py::type_error("_batch_seconds takes float64 arrays");
  BatchTiming t{};
  {
    py::gil_scoped_release release;
    t = time_batch_call(arrays, kernel, p, passes);
  }
  return py::make_tuple(t.best_seconds, t.cpu_seconds, t.closures);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= text.size() && !text.empty()) {
    const std::size_t comma = text.find(", ", from);
    out.push_back(text.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) break;
    from = comma + 2;
  }
  return out;
}

// The catalogues as `fcstudy kernels` lists them, one dict a kernel.
py::list kernels() {
  py::list out;
  auto add = [&](const std::vector<KernelInfo>& catalog, const char* command, int dim, const char* contacts) {
    for (const KernelInfo& k : catalog)
      out.append(py::dict("name"_a = k.name, "dim"_a = dim, "command"_a = command, "contacts"_a = contacts,
                          "summary"_a = k.summary, "source"_a = k.source,
                          "precisions"_a = split_list(precision_list(k)), "limits"_a = k.blind_spot));
  };
  add(kernel_catalog(), "classify", 2, "3");
  add(kernel3_catalog(), "classify3d", 3, "3");
  add(n_kernel_catalog(), "classify", 2, "N");
  return out;
}

}  // namespace

}  // namespace fc::python

PYBIND11_MODULE(fcstudy, m) {
  using namespace fc::python;
  m.doc() =
      "Exact force-closure tests of planar and spatial grasps over NumPy arrays (three\n"
      "contacts; planar also any number of contacts).\n\n"
      "float64 inputs mean their exact binary values; object arrays of fractions.Fraction,\n"
      "int or str (1120/6351, 0.1, 0x1.8p-1) mean exact rationals.";
  m.attr("__version__") = FC_VERSION;
  m.def("force_closure", &force_closure, "points"_a, "normals"_a, "mu"_a, "kernel"_a = "ns",
        "precision"_a = "filtered", "epsilon"_a = py::none(), "threads"_a = 0,
        "Verdicts of M planar grasps of N contacts: points and inward normals of shape\n"
        "(M, N, 2), mu a scalar, (M,) or (M, N). Returns an int8 array (M,): 1 force closure,\n"
        "0 not, -1 undecided (only the interval precision can be). kernel and precision are\n"
        "the names `fcstudy kernels` lists; epsilon is zc's tolerance; threads 0 means every core.\n\n"
        "Which test runs: N = 3 with a three-contact kernel (ns, bm, ...; also hull-exact and\n"
        "qhull, which are in both catalogues) is the three-contact test, mu > 0. Any other N,\n"
        "or an N-contact-only kernel (ns-n, lp, ...; contacts 'N' in kernels()) on any N, is\n"
        "the N-contact test (N from 1 to 100000), where mu may be 0 (a frictionless contact);\n"
        "a three-contact-only kernel on N != 3 raises ValueError.\n\n"
        "float64 inputs mean their exact binary values (three contacts: the C++ batch API,\n"
        "without exact rationals but where a precision needs them); object arrays of Fraction, int or str mean\n"
        "exact rationals. NaN, infinities, bad shapes, zero normals, mu < 0 and, in the\n"
        "three-contact test, mu = 0 raise ValueError.");
  m.def("force_closure3d", &force_closure3d, "points"_a, "normals"_a, "mu"_a, "kernel"_a = "ns",
        "precision"_a = "filtered", "facets"_a = fc::kDefaultPyramidFacets, "threads"_a = 0,
        "Verdicts of M spatial grasps with circular friction cones: points and inward normals\n"
        "of shape (M, 3, 3), mu a scalar, (M,) or (M, 3). Returns int8 (M,) as force_closure;\n"
        "facets is the 6D peers' pyramid of a circular cone.");
  m.def("read_grasps", &read_grasp_file, "path"_a, "exact"_a = true,
        "Reads a .grasps (planar) or .grasps3 (spatial, circular lines) file into a dict:\n"
        "points (M, 3, D), normals (M, 3, D), mu (M, 3), expected (M,) int8 (-1: not stated),\n"
        "line (M,) for the three-contact lines, and n: a dict {N: group} of the `n` lines\n"
        "(N contacts, any N; also N = 3), each group a dict of the same keys with shapes\n"
        "(K, N, 2), (K, N, 2), (K, N), (K,), (K,), so that force_closure(g['n'][N]['points'], ...)\n"
        "takes it. exact=True: object arrays of fractions.Fraction; False: float64 (nearest).\n"
        "A bad line raises ValueError 'file:line: reason'.");
  m.def("write_grasps", &write_grasp_file, "path"_a, "points"_a, "normals"_a, "mu"_a, "expected"_a = py::none(),
        "n_lines"_a = false,
        "Writes grasps (arrays as force_closure takes them) to a .grasps or, for a path ending\n"
        "in .grasps3 and (M, 3, 3) arrays, a .grasps3 file; every number written exactly.\n"
        "Planar arrays of N != 3 contacts (or any N with n_lines=True) are written as `n` lines\n"
        "(mu >= 0); N = 3 otherwise as three-contact lines (mu > 0).");
  m.def("_batch_seconds", &batch_seconds, "points"_a, "normals"_a, "mu"_a, "kernel"_a = "ns",
        "precision"_a = "filtered", "passes"_a = 1,
        "For benchmarks: (best wall seconds, CPU seconds a pass, force closures) of the one C++\n"
        "batch call fc::force_closure (one thread) on float64 three-contact arrays, laid out as a\n"
        "batch beforehand (not timed); the wall time is the best of `passes` runs.");
  m.def("kernels", &kernels,
        "The force-closure kernels as `fcstudy kernels` lists them: one dict a kernel with\n"
        "name, dim (2 or 3), command, summary, source, precisions and limits.");
}
