// The exact reference (paper Sec. 4.1.7): build the convex hull of the
// primitive wrenches with CGAL's quickhull over an exact kernel and ask
// whether the origin is strictly inside it. This kernel shares no predicate
// code with the others (it depends only on the wrenches, computed exactly),
// so that it can serve as the independent truth of every differential test.
//
// Meaning (docs/input.md): force closure iff the wrenches positively span R^3,
// i.e. the origin is strictly inside their convex hull. A hull of lower
// dimension, or an origin on the hull's boundary, is NOT force closure.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <vector>

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/wrenches.hpp"

namespace fc {

// The grasp's exact verdict: the input rationals are used as they are (no
// rounding anywhere), the six wrenches are computed in mpq_class.
bool hull_exact_force_closure(const Grasp& g);

// The same for a grasp already in exact cone form.
bool hull_exact_force_closure(const ConeGrasp<mpq_class>& g);

// Wrench level: is the origin strictly inside the convex hull of these
// wrenches? Any number of wrenches (fewer than four never is), so that an
// N-finger extension can reuse the reference.
bool hull_exact_force_closure(const Wrench<mpq_class>* w, std::size_t n);
bool hull_exact_force_closure(const std::array<Wrench<mpq_class>, 6>& w);
bool hull_exact_force_closure(const std::vector<Wrench<mpq_class>>& w);

}  // namespace fc
