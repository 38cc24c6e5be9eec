// Helpers of the N-contact tests: grasps from rationals as text, the kernel
// under each policy, and the exact reference.
#pragma once

#include <vector>

#include "corpus/n/n_grasp.hpp"
#include "kernels/n/evaluate_n.hpp"
#include "kernels/n/ns_n.hpp"
#include "kernels/n/references_n.hpp"
#include "test_support.hpp"

namespace fc::test {

// {x, y, nx, ny, mu} a contact, every number as text.
inline NGrasp n_grasp(const std::vector<std::vector<const char*>>& contacts) {
  NGrasp g;
  for (const auto& c : contacts) g.contacts.push_back(normal(c[0], c[1], c[2], c[3], c[4]));
  return g;
}

inline bool ns_n_exact(const NGrasp& g) {
  return evaluate_n<precision::Exact>(NsNKernel{}, g) == Verdict::ForceClosure;
}

inline NsNTrace ns_n_exact_trace(const NGrasp& g) { return ns_n_trace_of_wrenches(integer_n_wrenches(g)); }

}  // namespace fc::test
