#include "kernels/qhull.hpp"

extern "C" {
#include <libqhull_r/libqhull_r.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>


namespace fc {

// The shared entry point takes double*: the Debian build of libqhull_r has
// double coordinates.
static_assert(std::is_same<coordT, double>::value, "qhull built with non-double coordinates");

const char* const kQhullGraspItOptions = "qhull Pp n Qx C-0.0001";
const char* const kQhullJoggleOptions = "qhull Pp QJ";

namespace {

// qhull writes its error reports to a FILE*, and a null errfile means
// stderr to qh_new_qhull, so give it /dev/null, opened once for the process
// (stdio locks the FILE, so concurrent calls may share it). If /dev/null
// cannot be opened we fall back to qhull's default (stderr): noisy, correct.
FILE* quiet_file() {
  static FILE* const f = std::fopen("/dev/null", "w");
  return f;
}

}  // namespace

double qhull_unit_factor(double largest, int dim) {
  // Qhull forms dim x dim determinants of the coordinates: in the plane
  // (dim 3) beyond about 2^340 they overflow, and Qhull 8.0 then
  // dereferences a bad facet (a segmentation fault in qh_normalize2, found
  // by `fcstudy fuzz` on the scaled family; corpus/regression/qhull-crash.grasps).
  // Wrenches far from unit size are therefore brought near it by an exact
  // power of two first, which keeps the hull's shape and the origin's place
  // in it. Within [2^-900/dim, 2^900/dim] (dim 3: [2^-300, 2^300], the range
  // of every ordinary planar grasp; dim 6: [2^-150, 2^150]) they go to Qhull
  // as given, so the study's GraspIt-style verdicts are unchanged there.
  const int limit = 900 / dim;
  const bool rescale = largest > std::ldexp(1.0, limit) || (largest > 0 && largest < std::ldexp(1.0, -limit));
  return rescale ? std::ldexp(1.0, -std::ilogb(largest)) : 1.0;
}

QhullResult qhull_origin_strictly_inside(double* points, int dim, std::size_t n, const char* options) {
  // qh_new_qhull takes a mutable command string.
  std::string cmd(options);

  FILE* err = quiet_file();
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  // qhull reads the points in place (ismalloc = False: it neither frees nor
  // keeps them after qh_freeqhull).
  const int exitcode =
      qh_new_qhull(qh, dim, static_cast<int>(n), points, False, &cmd[0], /*outfile=*/nullptr, err);

  QhullResult r{false, exitcode != 0};
  if (exitcode == 0) {
    bool inside = true, any = false;
    facetT* facet;
    FORALLfacets {
      any = true;
      if (!(facet->offset < 0)) {  // also rejects a NaN offset
        inside = false;
        break;
      }
    }
    r.force_closure = any && inside;
  }

  // Free everything, after an error too (qh_new_qhull has longjmp'ed back
  // to its own setjmp and returned the code; the structures are valid).
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return r;
}

QhullResult qhull_force_closure(const Wrench<double>* w, std::size_t n, const char* options) {
  coordT small[3 * 8];
  std::vector<coordT> large;
  coordT* pts = small;
  if (n > 8) {
    large.resize(3 * n);
    pts = large.data();
  }
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(w[i].fx) || !std::isfinite(w[i].fy) || !std::isfinite(w[i].tau)) {
      return {false, true};
    }
    largest = std::max({largest, std::fabs(w[i].fx), std::fabs(w[i].fy), std::fabs(w[i].tau)});
  }
  // An exact power of two (qhull_unit_factor), 1 for ordinary grasps.
  const double unit = qhull_unit_factor(largest, 3);
  for (std::size_t i = 0; i < n; ++i) {
    pts[3 * i] = unit * w[i].fx;
    pts[3 * i + 1] = unit * w[i].fy;
    pts[3 * i + 2] = unit * w[i].tau;
  }
  return qhull_origin_strictly_inside(pts, 3, n, options);
}

QhullResult qhull_force_closure(const ConeGrasp<double>& g, const char* options) {
  const std::array<Wrench<double>, 6> w = primitive_wrenches(g);
  return qhull_force_closure(w.data(), w.size(), options);
}

QhullResult qhull_force_closure(const ConeGrasp<double>& g) {
  return qhull_force_closure(g, kQhullGraspItOptions);
}

QhullResult qhull_force_closure(const Grasp& g) {
  return qhull_force_closure(to_cone_grasp<double>(g));
}

}  // namespace fc
