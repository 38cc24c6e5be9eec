// kernels/qhull, GraspIt!'s check through libqhull_r: the obvious verdicts on
// generic grasps (derivations in tests/hand_built_grasps.hpp) and wrench sets
// (derivations beside each case), the sign convention of qhull's facet
// offsets, the error path on a flat (Fig. 8) grasp, and repeated calls without
// memory growth.
#include <catch2/catch.hpp>

#include <gmpxx.h>

#include <cstdio>
#include <limits>
#include <vector>

#include <unistd.h>  // sysconf

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/qhull.hpp"
#include "kernels/wrenches.hpp"
#include "hand_built_grasps.hpp"

using fc::Grasp;
using fc::qhull_force_closure;
using fc::QhullResult;
using WD = fc::Wrench<double>;

namespace {

// Resident set size in bytes (Linux /proc/self/statm, second field).
long resident_bytes() {
  long pages_total = 0, pages_resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = 0;
    std::fclose(f);
  }
  return pages_resident * sysconf(_SC_PAGESIZE);
}

}  // namespace

TEST_CASE("qhull: obvious verdicts on generic grasps", "[qhull]") {
  SECTION("force closure, wide margin") {
    for (const Grasp& g : {fc::test::circle_120("1"), fc::test::antipodal_plus_third()}) {
      const QhullResult r = qhull_force_closure(fc::to_cone_grasp<double>(g));
      CHECK_FALSE(r.precision_error);
      CHECK(r.force_closure);
      const QhullResult j = qhull_force_closure(fc::to_cone_grasp<double>(g), fc::kQhullJoggleOptions);
      CHECK_FALSE(j.precision_error);
      CHECK(j.force_closure);
    }
  }
  SECTION("not force closure, wide margin") {
    const QhullResult r = qhull_force_closure(fc::test::all_torques_positive());
    CHECK_FALSE(r.precision_error);
    CHECK_FALSE(r.force_closure);
  }
}

TEST_CASE("qhull: facet offsets are the origin's signed distance (outward normals)", "[qhull]") {
  // The +-unit axes: an octahedron about the origin, every facet offset is
  // -1/sqrt(3) < 0: force closure.
  std::vector<WD> octa{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  QhullResult r = qhull_force_closure(octa.data(), octa.size());
  CHECK_FALSE(r.precision_error);
  CHECK(r.force_closure);

  // The same octahedron moved by (0, 0, 3): the origin is outside, below the
  // bottom vertex; a facet has offset > 0. If the sign convention were the
  // other way round, this would read as force closure and the one above not.
  for (WD& w : octa) w.tau += 3;
  r = qhull_force_closure(octa.data(), octa.size());
  CHECK_FALSE(r.precision_error);
  CHECK_FALSE(r.force_closure);

  // Moved by (1/2, 0, 0) only: the origin is still strictly inside.
  for (WD& w : octa) {
    w.tau -= 3;
    w.fx += 0.5;
  }
  r = qhull_force_closure(octa.data(), octa.size());
  CHECK(r.force_closure);
}

TEST_CASE("qhull: a flat (Fig. 8) grasp is an error or not force closure, never a crash", "[qhull]") {
  const QhullResult r = qhull_force_closure(fc::test::fig8_flat_face("1/2"));
  CHECK_FALSE(r.force_closure);
  // GraspIt's options do not joggle: qhull reports the flat initial simplex
  // as an error, which GraspIt (and we) turn into "not force closure".
  CHECK(r.precision_error);

  // Joggled, the points become a thin full-dimensional set near the plane
  // fy = 1, still far from the origin.
  const QhullResult j = qhull_force_closure(fc::to_cone_grasp<double>(fc::test::fig8_flat_face("1/2")),
                                            fc::kQhullJoggleOptions);
  CHECK_FALSE(j.force_closure);
}

TEST_CASE("qhull: degenerate and non-finite inputs are errors, not crashes", "[qhull]") {
  std::vector<WD> three{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  QhullResult r = qhull_force_closure(three.data(), three.size());
  CHECK_FALSE(r.force_closure);
  CHECK(r.precision_error);

  std::vector<WD> bad{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1},
                      {0, 0, std::numeric_limits<double>::infinity()}};
  r = qhull_force_closure(bad.data(), bad.size());
  CHECK_FALSE(r.force_closure);
  CHECK(r.precision_error);
  bad.back().tau = std::numeric_limits<double>::quiet_NaN();
  r = qhull_force_closure(bad.data(), bad.size());
  CHECK_FALSE(r.force_closure);
  CHECK(r.precision_error);
}

TEST_CASE("qhull: 10,000 calls do not grow memory", "[qhull]") {
  const fc::ConeGrasp<double> good = fc::to_cone_grasp<double>(fc::test::circle_120("1"));
  const fc::ConeGrasp<double> flat = fc::to_cone_grasp<double>(fc::test::fig8_flat_face("1/2"));
  // Warm up (the first calls allocate stdio buffers, /dev/null's FILE, ...).
  for (int i = 0; i < 100; ++i) {
    qhull_force_closure(good);
    qhull_force_closure(flat);
  }
  const long before = resident_bytes();
  int fc_count = 0, errors = 0;
  for (int i = 0; i < 10000; ++i) {
    // Alternate the success path and the error (longjmp) path: a leak in
    // either would show.
    const QhullResult r = qhull_force_closure(i % 2 ? good : flat);
    fc_count += r.force_closure;
    errors += r.precision_error;
  }
  const long after = resident_bytes();
  CHECK(fc_count == 5000);
  CHECK(errors == 5000);
  INFO("resident before " << before << " B, after " << after << " B");
  // One qhull run allocates tens of kilobytes; leaking any of it 10,000 times
  // would be hundreds of megabytes. 1 MiB of slack is allocator noise.
  CHECK(after - before < (1L << 20));
}
