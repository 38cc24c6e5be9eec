// What a double build sees of an exact input: every number rounded to the
// nearest double (predicates' nearest_double), then taken exactly again, so
// the exact verdict of the rounded grasp can be compared with the truth (the
// "input rounding" half of a double build's errors).
#pragma once

#include "corpus/grasp.hpp"

namespace fc {

// Throws std::domain_error for a number outside double's range.
Contact rounded_contact(const Contact& c);
Grasp rounded_grasp(const Grasp& g);

}  // namespace fc
