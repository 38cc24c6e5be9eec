// GraspIt!'s grasp-wrench-space test for spatial grasps: the convex hull of
// the 6D primitive wrenches (f, p x f) built by qhull (libqhull_r) in double,
// force closure iff the origin is strictly inside every facet (offset < 0
// for every facet of the hull). The planar wrapper's conventions apply
// (kernels/qhull.hpp: GraspIt's option string "qhull Pp n Qx C-0.0001", the
// strict offset test, a qhull error return counted as NOT force closure as
// GraspIt does, messages to /dev/null); in 6D this is GraspIt's own case
// (GWS::buildHyperplanesFromWrenches works on 6D wrenches for 3D grasps).
//
// Wrenches: kernels/3d/wrenches6.hpp's primitive_wrenches6, torques about
// the coordinate origin, unscaled (GraspIt's units: the 1e-4 centrum radius
// is absolute), circular cones linearized by the inscribed pyramid of
// `facets` edges; only wrenches far outside [2^-150, 2^150] are brought near
// unit size by an exact power of two (qhull_unit_factor), where qhull's 6x6
// determinants would otherwise overflow.
//
// Each call owns its qhT and its point buffer (thread_local, reused):
// callable repeatedly and from several threads.
#pragma once

#include <cstddef>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/qhull.hpp"

namespace fc {

// Wrench level; options must start with "qhull". A non-finite coordinate is
// reported as a precision error without calling qhull.
QhullResult qhull6_force_closure(const std::vector<Wrench6d>& w, const char* options = kQhullGraspItOptions);

// The grasp as a double build sees it (every input rounded to nearest).
QhullResult qhull6_force_closure(const Grasp3& g, int facets = kDefaultPyramidFacets,
                                 const char* options = kQhullGraspItOptions);

}  // namespace fc
