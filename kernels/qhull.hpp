// The force-closure check grasping users actually run: GraspIt!'s, which
// builds the hull of the primitive wrenches with qhull in double precision
// and calls the grasp force closure when the origin is inside every facet's
// halfspace. Reproduced on the six planar wrenches (fx, fy, tau), torques
// about the coordinate origin, with the reentrant libqhull_r.
//
// Options: GraspIt! source, graspit-simulator/graspit, src/gws.cpp,
// GWS::buildHyperplanesFromWrenches, the same in both revisions read
// (commits 2722a29b and 50606bd7):
//     "qhull Pp n Qx C-0.0001"
// i.e. no precision warnings (Pp), print normals (n: output only, nothing is
// printed here), exact pre-merges (Qx) and pre-merging with an absolute
// centrum radius of 1e-4 (C-0.0001). GraspIt does not joggle: "qhull Pp QJ"
// is not in its hull code (that string is used by other qhull callers); it is
// offered beside GraspIt's options for the study. The wrenches are passed as
// they are, torques about (0, 0) unscaled, so the 1e-4 radius is absolute in
// the grasp's own units.
//
// A qhull error return (singular / flat input, precision error, ...) is
// reported as precision_error with force_closure false, as GraspIt does (its
// build fails and the GWS is cleared, which leaves forceClosure false).
//
// Verdict: qhull's facet hyperplanes are normal.x + offset = 0 with outward
// unit normals, so the origin's signed distance to a facet is its offset;
// force closure iff every offset < 0 (origin strictly inside). GraspIt's own
// test (GWS::computeHyperplaneMetrics) only rejects offset > 0, so it calls
// an origin exactly on a facet force closure; we use the strict test, which
// is the meaning of force closure (docs/input.md). The two differ only when an
// offset is exactly 0.0.
//
// Each call owns its qhT (no global state): callable repeatedly and from
// several threads. qhull's messages go to /dev/null.
#pragma once

#include <cstddef>

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/wrenches.hpp"

namespace fc {

struct QhullResult {
  bool force_closure;
  bool precision_error;  // qhull returned an error code (then force_closure is false)
};

// GraspIt!'s option string (see above) and the joggled alternative.
extern const char* const kQhullGraspItOptions;  // "qhull Pp n Qx C-0.0001"
extern const char* const kQhullJoggleOptions;   // "qhull Pp QJ"

// The six wrenches of g, torques about (0, 0), GraspIt!'s options.
QhullResult qhull_force_closure(const ConeGrasp<double>& g);
QhullResult qhull_force_closure(const ConeGrasp<double>& g, const char* options);

// The grasp as a double build sees it (every input rounded to nearest).
QhullResult qhull_force_closure(const Grasp& g);

// Wrench level, any number of wrenches. options must start with "qhull".
// A non-finite coordinate is reported as a precision error without calling
// qhull (qhull has no defined behaviour on inf/NaN).
QhullResult qhull_force_closure(const Wrench<double>* w, std::size_t n,
                                const char* options = kQhullGraspItOptions);

// The pieces the 6D wrapper (kernels/3d/qhull6.hpp) shares with this one.
// The exact power of two that brings points of dimension dim whose largest
// |coordinate| is `largest` near unit size when they are far from it (see
// qhull.cpp), else 1.
double qhull_unit_factor(double largest, int dim);
// Is the origin strictly inside every facet of the hull of the n points of
// dimension dim (row-major, finite, read in place)? qhull's messages go to
// /dev/null; an error return is {false, true}.
QhullResult qhull_origin_strictly_inside(double* points, int dim, std::size_t n, const char* options);

}  // namespace fc
