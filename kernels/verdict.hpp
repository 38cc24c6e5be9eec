// What a precision policy answers (Verdict), the stages of the filtered
// policy (FilterStage) and how often each decided (FilterStats), and the
// traits a kernel declares to choose its stages. Shared by every grasp kind
// (kernels/policy_evaluation.hpp runs the policies once for all of them).
#pragma once

#include <cstdint>
#include <type_traits>

namespace fc {

enum class Verdict : std::uint8_t { NotForceClosure = 0, ForceClosure = 1, Undecided = 2 };

inline Verdict verdict(bool force_closure) {
  return force_closure ? Verdict::ForceClosure : Verdict::NotForceClosure;
}
inline char verdict_char(Verdict v) {
  return v == Verdict::ForceClosure ? '1' : v == Verdict::NotForceClosure ? '0' : '?';
}

// The stages of the filtered policy, in the order they are tried; the first
// that certifies every sign of the kernel decides the grasp.
enum class FilterStage : std::uint8_t {
  Static,      // double arithmetic against constant bounds (static_filter kernels)
  SemiStatic,  // SemiStaticDouble (division-free kernels)
  Bounded,     // BoundedDouble
  Certified,   // semi-static, each uncertain predicate decided alone exactly
  ExactFixed,  // exact, fixed-width integers on the stack (exact_on_integers kernels)
  ExactGmp,    // exact, GMP
};
constexpr int kFilterStages = 6;
inline const char* filter_stage_name(FilterStage s) {
  static const char* const names[kFilterStages] = {"static", "semi-static", "bounded", "certified",
                                                            "exact-fixed", "exact-gmp"};
  return names[static_cast<int>(s)];
}

// How often the filtered policy had to fall back to exact arithmetic, and
// which stage decided each evaluation (decided[stage]; the exact policy
// counts its two exact stages there too).
struct FilterStats {
  std::uint64_t evaluations = 0;
  std::uint64_t fallbacks = 0;  // decided by an exact stage
  std::uint64_t decided[kFilterStages] = {};
  std::uint64_t decided_by(FilterStage s) const { return decided[static_cast<int>(s)]; }
  void count(FilterStage s) { ++decided[static_cast<int>(s)]; }
};
inline void count_stage(FilterStats* stats, FilterStage s) {
  if (stats) stats->count(s);
}


// A kernel that declares `static constexpr bool exact_on_integers = true`
// decides the same on the integer-scaled grasp (kernels/integer_cone_grasp.hpp),
// where its exact build runs on GMP integers instead of rationals.
template <class Kernel, class = void>
struct is_exact_on_integers : std::false_type {};
template <class Kernel>
struct is_exact_on_integers<Kernel, std::void_t<decltype(Kernel::exact_on_integers)>>
    : std::bool_constant<Kernel::exact_on_integers> {};

// A kernel that declares `static constexpr bool division_free = true` has
// only polynomial signs, so its filter stage can be the cheap semi-static
// bound (SemiStaticDouble); any other kernel gets BoundedDouble.
template <class Kernel, class = void>
struct is_division_free : std::false_type {};
template <class Kernel>
struct is_division_free<Kernel, std::void_t<decltype(Kernel::division_free)>>
    : std::bool_constant<Kernel::division_free> {};

// A kernel that declares `static constexpr bool static_filter = true` takes
// only the signs predicates/static_filter_double.hpp bounds (NS-hom: torques
// and orientations of dual points), so its first filter stage is the static
// one.
template <class Kernel, class = void>
struct has_static_filter : std::false_type {};
template <class Kernel>
struct has_static_filter<Kernel, std::void_t<decltype(Kernel::static_filter)>>
    : std::bool_constant<Kernel::static_filter> {};

}  // namespace fc
