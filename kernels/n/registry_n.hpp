// The N-contact catalogue (kernels that take `n` lines, any number of
// contacts) and how to bind one to a precision. kernels/registry.cpp's
// Classifier uses it for the `n` lines of a file, so that `fcstudy classify
// --kernel K` runs K on every line kind: an N-contact kernel also takes the
// three-contact lines (as grasps of N = 3).
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "corpus/n/n_grasp.hpp"
#include "kernels/registry.hpp"

namespace fc {

using NRunner = std::function<Verdict(const NGrasp&, ClassifyStats&)>;

const std::vector<KernelInfo>& n_kernel_catalog();
const KernelInfo* find_n_kernel(std::string_view name);  // nullptr if absent

// The kernel `name` under `precision`; std::invalid_argument (as
// checked_kernel) for an unknown name or a precision it refuses.
NRunner bind_n_kernel(std::string_view name, const PrecisionChoice& precision);

}  // namespace fc
