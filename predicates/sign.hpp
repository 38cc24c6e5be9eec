// The one place where a number becomes a branch. Every kernel asks for the
// sign of a value through fc::sign(); a number type that cannot decide the
// sign (an interval straddling zero, a midpoint-radius value whose radius
// covers zero, a value that overflowed) throws fc::Uncertain, and the policy
// wrapper (precision.hpp) decides what that means: "undecided" for the
// interval build, a rerun in exact arithmetic for the filtered build.
#pragma once

#include <exception>

namespace fc {

// Thrown when a sign cannot be certified in the number type at hand.
struct Uncertain : std::exception {
  const char* what() const noexcept override { return "sign of an uncertain value"; }
};

// The no-throw protocol, for number types whose throw would cost more than
// the run it aborts (a C++ throw costs some thirty double runs of NS-hom):
// such a type records an uncertain sign here and returns an arbitrary one,
// the kernel runs to its end, and the caller discards the run. Only a kernel
// whose control flow is finite and in range for ANY sequence of signs may be
// run that way (predicates/static_filter_double.hpp argues it for NS-hom);
// the one caller that reads the flag is certified_run() in
// kernels/policy_evaluation.hpp. Per thread, so parallel loops do not mix
// their runs.
namespace detail {
inline thread_local bool uncertain_sign_seen = false;
}
inline void flag_uncertain_sign() noexcept { detail::uncertain_sign_seen = true; }
inline void clear_uncertain_sign() noexcept { detail::uncertain_sign_seen = false; }
inline bool uncertain_sign_seen() noexcept { return detail::uncertain_sign_seen; }

// Signs are plain ints -1, 0, +1 so that products and comparisons of signs
// read like the paper's t_i^p * t_j^p < 0 tests.
inline int sign(double x) noexcept { return (x > 0.0) - (x < 0.0); }

}  // namespace fc
