// One wrong triple of a Table V method, drawn twice: in 3D (the object
// faintly, the contact triangle, each circular friction cone as its rim and
// four generators, and, for a peer, its inscribed pyramid's edges dashed)
// and in the contact plane (the planar slices of the cones that the
// reduction hands to the planar test, or the reduction's case when some cone
// does not cross the plane).
#pragma once

#include <gmpxx.h>

#include "reports/3d/object3.hpp"
#include "reports/3d/table5.hpp"
#include "support/svg.hpp"

namespace fc {

Svg wrong_grasp3d_figure(const Object3Input& object, const mpq_class& mu, const Method5& method, int facets);

}  // namespace fc
