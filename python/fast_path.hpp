// The float64 fast path of fcstudy.force_closure: when every input number is
// a float64, a build in double, interval or the filtered policy can take the
// doubles as they are (each is exactly representable in those number types,
// so NT(d) is the from_rational<NT> of its exact value), with no GMP rational
// made per coordinate. The filtered policy tries its first stage on those
// numbers and only when that stage cannot decide builds the exact grasp and
// hands both to Evaluate<Filtered>::run_prepared (kernels/evaluate.hpp),
// which runs the remaining stages and the exact fallback: the verdicts are
// the exact-rational path's, by construction, and the stage logic stays in
// one place. Other precisions (exact, mpfr:BITS), N-contact grasps and
// object arrays take the rational path (Classifier).
#pragma once

#include <cstddef>
#include <functional>
#include <string_view>

#include "grasp_arrays.hpp"
#include "kernels/registry.hpp"

namespace fc::python {

// Decides grasp i of three-contact planar arrays whose numbers are all
// float64 (GraspArrays::all_double). Stateless: one may serve every thread.
using FastRunner = std::function<Verdict(const GraspArrays&, std::size_t)>;

// The fast runner of (kernel, precision, options), or an empty function when
// that combination has none (the caller then uses Classifier). Assumes the
// kernel and precision were already checked (Classifier's constructor).
FastRunner fast_runner(std::string_view kernel, const PrecisionChoice& precision, const KernelOptions& options);

}  // namespace fc::python
