#include "fast_path.hpp"

#include <CGAL/FPU.h>

#include <string>

#include "kernels/bm/bm.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/gjk/gjk.hpp"
#include "kernels/llc/llc.hpp"
#include "kernels/ns/ns.hpp"
#include "kernels/static_filter_grasp.hpp"

namespace fc::python {

namespace {

using Kind = PrecisionChoice::Kind;
using Filtered = Evaluate<precision::Filtered>;

// Grasp i in NT straight from the doubles: the inputs are exact in NT, and
// the edges n +- mu rot90(n) are computed in NT by the very expressions of
// to_cone_contact (kernels/cone_grasp.hpp), so the result is the
// to_cone_grasp<NT> of the exact grasp.
template <class NT>
ConeGrasp<NT> cone_grasp_of(const GraspArrays& a, std::size_t i) {
  ConeGrasp<NT> out;
  for (std::size_t c = 0; c < 3; ++c) {
    ConeContact<NT>& k = out.c[c];
    k.x = NT(a.point(i, c, 0));
    k.y = NT(a.point(i, c, 1));
    const NT nx(a.normal(i, c, 0)), ny(a.normal(i, c, 1)), mu(a.mu(i, c));
    k.lx = nx - mu * ny;
    k.ly = ny + mu * nx;
    k.rx = nx + mu * ny;
    k.ry = ny - mu * nx;
  }
  return out;
}

// The filtered policy's first stage on the doubles; undecided, the exact
// grasp is built and run_prepared decides (trying that stage again, which
// costs one kernel call on the rare grasps that get there).
template <class Kernel>
Verdict filtered(const Kernel& kernel, const GraspArrays& a, std::size_t i) {
  const ConeGrasp<Filtered::filter_number<Kernel>> fast = cone_grasp_of<Filtered::filter_number<Kernel>>(a, i);
  try {
    if constexpr (has_static_filter<Kernel>::value) {
      ConeGrasp<StaticFilterDouble> unit;
      if (to_static_filter_grasp(fast, unit)) return verdict(kernel(unit));
    } else if constexpr (is_division_free<Kernel>::value) {
      if (semi_static_range_ok(fast)) return verdict(kernel(fast));
    } else {
      return verdict(kernel(fast));
    }
  } catch (const Uncertain&) {
  }
  return Filtered::run_prepared(kernel, fast, a.planar(i));
}

template <class Kernel>
FastRunner bind(Kind kind) {
  switch (kind) {
    case Kind::Double:
      return [](const GraspArrays& a, std::size_t i) { return verdict(Kernel{}(cone_grasp_of<double>(a, i))); };
    case Kind::Interval:
      return [](const GraspArrays& a, std::size_t i) {
        CGAL::Protect_FPU_rounding<true> upward;  // as Evaluate<Interval>: the edges are rounded outward too
        try {
          return verdict(Kernel{}(cone_grasp_of<fc::Interval>(a, i)));
        } catch (const Uncertain&) {
          return Verdict::Undecided;
        }
      };
    case Kind::Filtered:
      return [](const GraspArrays& a, std::size_t i) { return filtered(Kernel{}, a, i); };
    default:
      return {};
  }
}

}  // namespace

FastRunner fast_runner(std::string_view kernel, const PrecisionChoice& precision, const KernelOptions& options) {
  // The kernels templated over the number type (those kAllPrecisions lists
  // in kernels/registry.cpp).
  if (kernel == "ns") return bind<NsKernel>(precision.kind);
  if (kernel == "ns-hom") return bind<NsHomogeneousKernel>(precision.kind);
  if (kernel == "bm") return bind<BmKernel>(precision.kind);
  if (kernel == "llc") return bind<LlcKernel>(precision.kind);
  if (kernel == "gjk") return bind<GjkKernel>(precision.kind);
  // A double-only kernel: its catalogue function on the doubles (zc's only
  // at its default tolerance, the one that function has).
  const KernelInfo* k = find_kernel(kernel);
  if (precision.kind != Kind::Double || !k || !k->double_fn) return {};
  if (kernel == "zc" && options.zc_epsilon != KernelOptions{}.zc_epsilon) return {};
  const DoubleKernelFn fn = k->double_fn;
  return [fn](const GraspArrays& a, std::size_t i) { return verdict(fn(cone_grasp_of<double>(a, i))); };
}

}  // namespace fc::python
