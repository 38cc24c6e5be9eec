#include "kernels/error_cause.hpp"

#include "corpus/input_rounding.hpp"
#include "kernels/hull_exact.hpp"

namespace fc {

ErrorCause error_cause(const Grasp& g, bool exact_verdict) {
  return hull_exact_force_closure(rounded_grasp(g)) != exact_verdict ? ErrorCause::InputRounding
                                                                      : ErrorCause::Arithmetic;
}

}  // namespace fc
