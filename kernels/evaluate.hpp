// evaluate<Policy>(kernel, grasp): the one wrapper that turns a kernel, a
// function object templated over the number type, into a verdict under a
// precision policy (predicates/precision.hpp). This is where an uncertain
// sign (fc::Uncertain) is caught: Interval answers Undecided, Filtered tries
// its stages in turn (FilterStage: static, semi-static, bounded, then the
// exact instantiation on the exact input) and counts which one decided.
#pragma once

#include <CGAL/FPU.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/fixed_width_grasp.hpp"
#include "kernels/integer_cone_grasp.hpp"
#include "kernels/small_integer_grasp.hpp"
#include "kernels/static_filter_grasp.hpp"
#include "predicates/precision.hpp"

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
  ExactFixed,  // exact, fixed-width integers on the stack (exact_on_integers kernels)
  ExactGmp,    // exact, GMP
};
constexpr int kFilterStages = 5;
inline const char* filter_stage_name(FilterStage s) {
  static const char* const names[kFilterStages] = {"static", "semi-static", "bounded", "exact-fixed", "exact-gmp"};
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

// Integers that fit a fixed width are decided on the stack, built from the
// input's limbs where its odd parts are short (kernels/small_integer_grasp.hpp),
// else through GMP (kernels/fixed_width_grasp.hpp); GMP decides the rest.
template <class Kernel>
bool exact_force_closure(const Kernel& kernel, const Grasp& g, FilterStats* stats = nullptr) {
  if constexpr (is_exact_on_integers<Kernel>::value) {
    if (const std::optional<bool> small = small_integer_force_closure(kernel, g)) {
      count_stage(stats, FilterStage::ExactFixed);
      return *small;
    }
    if (const std::optional<bool> fixed = fixed_width_force_closure(kernel, g)) {
      count_stage(stats, FilterStage::ExactFixed);
      return *fixed;
    }
    count_stage(stats, FilterStage::ExactGmp);
    return kernel(to_integer_cone_grasp(g));
  } else {
    count_stage(stats, FilterStage::ExactGmp);
    return kernel(to_cone_grasp<Rational>(g));
  }
}

template <class Policy>
struct Evaluate {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const Grasp& g, FilterStats* = nullptr) {
    return verdict(kernel(to_cone_grasp<typename Policy::number>(g)));
  }
};

template <>
struct Evaluate<precision::Exact> {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const Grasp& g, FilterStats* stats = nullptr) {
    if (stats) ++stats->evaluations;
    return verdict(exact_force_closure(kernel, g, stats));
  }
};

template <>
struct Evaluate<precision::Interval> {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const Grasp& g, FilterStats* = nullptr) {
    CGAL::Protect_FPU_rounding<true> upward;  // once per evaluation, not per operation
    try {
      return verdict(kernel(to_cone_grasp<fc::Interval>(g)));
    } catch (const Uncertain&) {
      return Verdict::Undecided;
    }
  }
};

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

// SemiStaticDouble's bound holds only for inputs of moderate magnitude.
inline bool semi_static_range_ok(const ConeGrasp<SemiStaticDouble>& g) {
  bool ok = true;
  for (const auto& c : g.c)
    for (const SemiStaticDouble* v : {&c.x, &c.y, &c.lx, &c.ly, &c.rx, &c.ry})
      ok &= SemiStaticDouble::in_safe_range(v->magnitude());
  return ok;
}

// The force-closure verdict is unchanged when every position is multiplied
// by one positive number (a similarity) and each cone edge by its own (the
// same ray). By powers of two this is exact on normal doubles, and the
// semi-static bound scales with it, so a grasp whose numbers are far from
// unit size (the scaled corpus family: 2^+-700) can still be decided by the
// filter. Scales positions by a common 2^a and each edge by its own 2^b to
// bring the largest of each group into [1, 2), in place; false, leaving g
// unchanged, if some number is not finite, subnormal, a nonzero input that
// rounded to zero, or would underflow when scaled (there scaling would hide
// a rounding the bound does not cover).
inline bool rescale_to_unit_size(ConeGrasp<SemiStaticDouble>& g) {
  for (const auto& c : g.c)
    for (const SemiStaticDouble* v : {&c.x, &c.y, &c.lx, &c.ly, &c.rx, &c.ry}) {
      const double m = v->magnitude();
      if (!(m == 0.0 || std::isnormal(m)) || !std::isfinite(v->value())) return false;
    }
  auto exponent_of = [](double a, double b) { return std::max(a, b) == 0.0 ? 0 : std::ilogb(std::max(a, b)); };
  // A number far below the largest of its group would underflow, perhaps to
  // an exact-looking zero: then the scaling is refused.
  bool exact = true;
  auto scale = [&exact](SemiStaticDouble& v, int k) {
    const double m = std::ldexp(v.magnitude(), k);
    exact = exact && (v.magnitude() == 0.0 || std::isnormal(m));
    v = SemiStaticDouble(std::ldexp(v.value(), k), m);
  };
  ConeGrasp<SemiStaticDouble> unit = g;
  double positions = 0;
  for (const auto& c : unit.c) positions = std::max({positions, c.x.magnitude(), c.y.magnitude()});
  const int a = -exponent_of(positions, 0);
  for (auto& c : unit.c) {
    scale(c.x, a);
    scale(c.y, a);
    const int left = -exponent_of(c.lx.magnitude(), c.ly.magnitude());
    const int right = -exponent_of(c.rx.magnitude(), c.ry.magnitude());
    scale(c.lx, left);
    scale(c.ly, left);
    scale(c.rx, right);
    scale(c.ry, right);
  }
  if (!exact) return false;
  g = unit;
  return true;
}

template <>
struct Evaluate<precision::Filtered> {
  template <class Kernel>
  using filter_number = std::conditional_t<is_division_free<Kernel>::value, SemiStaticDouble, BoundedDouble>;

  template <class Kernel>
  static Verdict run(const Kernel& kernel, const Grasp& g, FilterStats* stats = nullptr) {
    return run_prepared(kernel, to_cone_grasp<filter_number<Kernel>>(g), g, stats);
  }
  // For callers (benchmarks, campaigns) that convert the input once: `fast`
  // is to_cone_grasp<filter_number<Kernel>>(g).
  template <class Kernel>
  static Verdict run_prepared(const Kernel& kernel, const ConeGrasp<filter_number<Kernel>>& fast, const Grasp& g,
                              FilterStats* stats = nullptr) {
    if (stats) ++stats->evaluations;
    if constexpr (has_static_filter<Kernel>::value) {
      ConeGrasp<StaticFilterDouble> unit;
      if (to_static_filter_grasp(fast, unit) && static_torques_certain(unit)) {
        try {
          const bool fc = kernel(unit);
          count_stage(stats, FilterStage::Static);
          return verdict(fc);
        } catch (const Uncertain&) {  // the semi-static stage tries next
        }
      }
      // Mostly an exact zero (a degenerate grasp), which no inexact stage
      // certifies: on small integers the exact answer costs less than
      // trying them (kernels/small_integer_grasp.hpp).
      if constexpr (is_exact_on_integers<Kernel>::value) {
        if (const std::optional<bool> fc = small_integer_force_closure(kernel, g, 127)) {
          count_stage(stats, FilterStage::ExactFixed);
          if (stats) ++stats->fallbacks;
          return verdict(*fc);
        }
      }
    }
    if constexpr (is_division_free<Kernel>::value) {
      if (const std::optional<bool> fc = semi_static_stage(kernel, fast)) {
        count_stage(stats, FilterStage::SemiStatic);
        return verdict(*fc);
      }
      // BoundedDouble bounds each operation by its computed result, not by
      // the magnitudes: it certifies some signs the semi-static bound does not.
      try {
        const bool fc = kernel(to_cone_grasp<BoundedDouble>(g));
        count_stage(stats, FilterStage::Bounded);
        return verdict(fc);
      } catch (const Uncertain&) {
      }
    } else {
      try {
        const bool fc = kernel(fast);
        count_stage(stats, FilterStage::Bounded);
        return verdict(fc);
      } catch (const Uncertain&) {
      }
    }
    if (stats) ++stats->fallbacks;
    return verdict(exact_force_closure(kernel, g, stats));
  }

 private:
  // The semi-static stage, on unit-size numbers where the input is beyond
  // SemiStaticDouble's safe range; nothing if a sign stays uncertain.
  template <class Kernel>
  static std::optional<bool> semi_static_stage(const Kernel& kernel, const ConeGrasp<SemiStaticDouble>& fast) {
    try {
      if (semi_static_range_ok(fast)) return kernel(fast);
      ConeGrasp<SemiStaticDouble> unit = fast;
      if (rescale_to_unit_size(unit) && semi_static_range_ok(unit)) return kernel(unit);
    } catch (const Uncertain&) {
    }
    return std::nullopt;
  }
};

template <class Policy, class Kernel>
Verdict evaluate(const Kernel& kernel, const Grasp& g, FilterStats* stats = nullptr) {
  return Evaluate<Policy>::run(kernel, g, stats);
}

}  // namespace fc
