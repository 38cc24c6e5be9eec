// The float64 path of fcstudy.force_closure for three-contact planar arrays:
// when every input number is a float64, the grasps are laid out as the
// structure of arrays of kernels/batch/grasp_batch.hpp straight from the
// NumPy buffers (each double means its exact binary value there too, so no
// GMP rational is made per number) and classified by the C++ batch API
// (kernels/batch/force_closure_batch.hpp), whose verdicts are the one-grasp
// path's for every kernel and precision the catalogue offers. The batch
// takes no kernel options: zc at a tolerance other than its default takes
// the rational path (Classifier).
#pragma once

#include <cstddef>
#include <cstdint>

#include "grasp_arrays.hpp"
#include "kernels/registry.hpp"

namespace fc::python {

// Whether the batch classifies (kernel, options); false: use Classifier.
bool batch_takes(std::string_view kernel, const KernelOptions& options);

// Verdict codes (1, 0, -1) of every grasp of `arrays` (three contacts, all
// float64) into out[0..size), on `threads` threads (0: every core). Needs no
// GIL. Assumes the kernel and precision were already checked (Classifier's
// constructor); rethrows what the batch throws.
void batch_verdicts(const GraspArrays& arrays, std::string_view kernel, const PrecisionChoice& precision,
                    int threads, std::int8_t* out);

// For the benchmark beside fcstudy.force_closure (python/bench): the
// grasps of `arrays` laid out once as one GraspBatch (not timed), then the
// best of `passes` timings of the single C++ call fc::force_closure on it
// (one thread, the batch API alone).
struct BatchTiming {
  double best_seconds;      // wall clock, the fastest pass
  double cpu_seconds;       // processor time a pass (std::clock): on a loaded
                            // machine the figure that compares with others
  std::uint64_t closures;   // force closures, to check against the module
};
BatchTiming time_batch_call(const GraspArrays& arrays, std::string_view kernel, const PrecisionChoice& precision,
                            int passes);

}  // namespace fc::python
