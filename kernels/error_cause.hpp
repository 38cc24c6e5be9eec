// Why a double build got a grasp wrong: its input already rounds to a grasp
// of the other exact verdict (input rounding), or its arithmetic erred. The
// study and the campaigns both split their errors this way.
#pragma once

#include "corpus/grasp.hpp"

namespace fc {

enum class ErrorCause { InputRounding, Arithmetic };

// For a grasp a double kernel got wrong: InputRounding iff the exact verdict
// (hull-exact) of rounded_grasp(g) already differs from `exact_verdict`.
ErrorCause error_cause(const Grasp& g, bool exact_verdict);

}  // namespace fc
