// PolicyEvaluation<Kind, Policy>: the precision policies (predicates/
// precision.hpp), written once for every grasp kind. A kernel is a function
// object templated over the number type; this is where an uncertain sign
// (fc::Uncertain) is caught and where the filtered policy's stages are
// tried in turn and counted. What differs between grasp kinds (three planar
// contacts, N planar contacts, three 3D contacts) is only how a grasp is
// rounded to a number type, how it is brought to unit size, which exact
// routes it has: a small traits type `Kind` says that:
//
//   Input                       the exact grasp;
//   rounded<NT>(g)              the grasp as a kernel in NT sees it;
//   filter_number_for<Kernel>   the number type of the first double stage;
//   Names                       a base of the filtered policy naming it for
//                               callers (filter_number, as a template of the
//                               kernel or, when one type serves all, a type);
//   in_semi_static_range(r), rescale_to_unit_size(r)
//                               on the SemiStaticDouble rounding;
//   static_stage_for<Kernel>, static_stage(kernel, fast)
//                               the static stage, its kernel run through
//                               certified_run (Kinds without one inherit
//                               WithoutOptionalStages: false, no stage);
//   exact_after_static(kernel, exact)
//                               with a static stage: a cheap exact route
//                               tried when it fails (or nothing), since what
//                               the static bound cannot certify is mostly an
//                               exact zero no inexact stage certifies either;
//                               `exact()` gives the exact grasp, called only
//                               by a Kind that has such a route (the 3D
//                               study's lazy callers build it only then);
//   certified_stage_for<Kernel>, certified_stage(kernel, semi_static, g)
//                               after an uncertain semi-static run: the same
//                               numbers, each uncertain predicate decided
//                               alone exactly (Kinds without one: as above);
//   bounded_after_uncertain     whether BoundedDouble still runs after the
//                               semi-static stage was uncertain (not only
//                               when it could not be used);
//   exact(kernel, g, stats)     the exact verdict, counting its stage.
//
// The policies:
//   Double, Mpfr<B>  the kernel on the rounded input;
//   Interval         one rounding guard per evaluation; uncertain -> Undecided;
//   Exact            Kind::exact;
//   Filtered         static (if the Kind and kernel have one) and the cheap
//                    exact route behind it, semi-static
//                    (rescaled to unit size when the input is beyond its
//                    range), certified (if any), BoundedDouble, then
//                    Kind::exact; the first stage that certifies every sign
//                    decides, and is counted.
#pragma once

#include <CGAL/FPU.h>

#include <optional>
#include <type_traits>

#include "kernels/verdict.hpp"
#include "predicates/precision.hpp"
#include "support/compiler_hints.hpp"


namespace fc {

// The base of a Kind without a static or a certified stage; a Kind that has
// one declares its own `..._for` (and the stage) over these. The stages are
// called only behind `if constexpr` on `..._for`, so a Kind without them
// needs no stub.
struct WithoutOptionalStages {
  template <class Kernel>
  static constexpr bool static_stage_for = false;
  template <class Kernel>
  static constexpr bool certified_stage_for = false;
};

// One stage's run of a kernel: its verdict if every sign was certified,
// else nothing. The one place where an uncertain sign is caught, in either
// protocol of predicates/sign.hpp: a thrown fc::Uncertain, or (for the
// no-throw number types) the per-thread flag, cleared before the run and
// read after it, so that a flagged run is discarded whatever it answered.
// Kinds' own stages (static_stage, certified_stage) run their kernels
// through it too.
template <class Kernel, class G>
std::optional<bool> certified_run(const Kernel& kernel, const G& g) {
  clear_uncertain_sign();
  try {
    const bool fc = kernel(g);
    if (!uncertain_sign_seen()) return fc;
  } catch (const Uncertain&) {
  }
  return std::nullopt;
}

template <class Kind, class Policy>
struct PolicyEvaluation {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const typename Kind::Input& g, FilterStats* = nullptr) {
    return verdict(kernel(Kind::template rounded<typename Policy::number>(g)));
  }
};

template <class Kind>
struct PolicyEvaluation<Kind, precision::Interval> {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const typename Kind::Input& g, FilterStats* = nullptr) {
    CGAL::Protect_FPU_rounding<true> upward;  // once per evaluation, not per operation
    if (const std::optional<bool> fc = certified_run(kernel, Kind::template rounded<fc::Interval>(g)))
      return verdict(*fc);
    return Verdict::Undecided;
  }
};

template <class Kind>
struct PolicyEvaluation<Kind, precision::Exact> {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const typename Kind::Input& g, FilterStats* stats = nullptr) {
    if (stats) ++stats->evaluations;
    return verdict(Kind::exact(kernel, g, stats));
  }
};

template <class Kind>
struct PolicyEvaluation<Kind, precision::Filtered> : Kind::Names {
  using Input = typename Kind::Input;
  template <class Kernel>
  using filter_number_for = typename Kind::template filter_number_for<Kernel>;
  template <class Kernel>
  using Fast = decltype(Kind::template rounded<filter_number_for<Kernel>>(std::declval<const Input&>()));

  template <class Kernel>
  static Verdict run(const Kernel& kernel, const Input& g, FilterStats* stats = nullptr) {
    return run_prepared(kernel, Kind::template rounded<filter_number_for<Kernel>>(g), g, stats);
  }
  // For callers (benchmarks, campaigns) that convert the input once: `fast`
  // is Kind::rounded<filter_number_for<Kernel>>(g).
  template <class Kernel>
  static Verdict run_prepared(const Kernel& kernel, const Fast<Kernel>& fast, const Input& g,
                              FilterStats* stats = nullptr) {
    return run_prepared_lazy(kernel, fast, [&g]() -> const Input& { return g; }, stats);
  }
  // The same, for callers that hold no exact grasp per evaluation (the 3D
  // study's loops over millions of triples of one contact set): `exact()`
  // returns the exact grasp and is called only when a stage needs it.
  template <class Kernel, class ExactGrasp>
  static Verdict run_prepared_lazy(const Kernel& kernel, const Fast<Kernel>& fast, ExactGrasp&& exact,
                                   FilterStats* stats = nullptr) {
    if (stats) ++stats->evaluations;
    if constexpr (Kind::template static_stage_for<Kernel>) {
      if (const std::optional<bool> fc = Kind::static_stage(kernel, fast)) {
        count_stage(stats, FilterStage::Static);
        return verdict(*fc);
      }
      if (const std::optional<bool> fc = Kind::exact_after_static(kernel, exact)) {
        count_stage(stats, FilterStage::ExactFixed);
        if (stats) ++stats->fallbacks;
        return verdict(*fc);
      }
    }
    if constexpr (std::is_same<filter_number_for<Kernel>, SemiStaticDouble>::value) {
      // The semi-static stage, on unit-size numbers where the input is
      // beyond SemiStaticDouble's safe range.
      std::optional<Fast<Kernel>> unit;
      const Fast<Kernel>* semi_static = nullptr;
      if (Kind::in_semi_static_range(fast)) {
        semi_static = &fast;
      } else {
        unit = fast;
        if (Kind::rescale_to_unit_size(*unit) && Kind::in_semi_static_range(*unit)) semi_static = &*unit;
      }
      if (semi_static) {
        if (const std::optional<bool> fc = certified_run(kernel, *semi_static)) {
          count_stage(stats, FilterStage::SemiStatic);
          return verdict(*fc);
        }
        if constexpr (Kind::template certified_stage_for<Kernel>) {
          if (const std::optional<bool> fc = Kind::certified_stage(kernel, *semi_static, exact())) {
            count_stage(stats, FilterStage::Certified);
            return verdict(*fc);
          }
        }
      }
      // BoundedDouble bounds each operation by its computed result, not by
      // the magnitudes: it certifies some signs the semi-static bound does
      // not, and takes the inputs powers of two cannot bring into range.
      if (!semi_static || Kind::bounded_after_uncertain) {
        if (const std::optional<bool> fc = certified_run(kernel, Kind::template rounded<BoundedDouble>(exact()))) {
          count_stage(stats, FilterStage::Bounded);
          return verdict(*fc);
        }
      }
    } else {
      if (const std::optional<bool> fc = certified_run(kernel, fast)) {
        count_stage(stats, FilterStage::Bounded);
        return verdict(*fc);
      }
    }
    if (stats) ++stats->fallbacks;
    return verdict(Kind::exact(kernel, exact(), stats));
  }

};

}  // namespace fc
