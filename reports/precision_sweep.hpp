// The precision sweep (`fcstudy sweep`): one kernel under MPFR at
// each precision of a range, against the exact verdict, on corpus families.
// Its question is how the error rate depends on the number of bits, which
// has an answer only where the degeneracy has a size: near:K moves every
// grasp by exactly the relative amount 2^-K off an exact degeneracy, so
// enough bits resolve it. On an exact degeneracy (collinear, infinity,
// boundary, copunctual) there is no size to resolve: any perturbation can
// flip the verdict, and more bits only make the perturbation smaller, so the
// curve need not fall at all. The writers say which of the two the data
// show, family by family, instead of assuming it.
//
// The exact reference (hull-exact) is computed once a grasp and reused for
// every precision. Counts are sums of per-grasp facts, so they do not depend
// on the thread count; times do.
//
// This header is the run; it includes the result types
// (reports/sweep_result.hpp), the curve analysis (reports/sweep_curve.hpp)
// and the writers (reports/sweep_writers.hpp), so that a caller that runs a
// sweep and writes it needs only this one.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "corpus/grasp.hpp"
#include "reports/sweep_curve.hpp"
#include "reports/sweep_result.hpp"
#include "reports/sweep_writers.hpp"

namespace fc {

// Empty if the config can run, else one line saying what is wrong (unknown
// kernel, a kernel without an MPFR build, bits outside 2..100000 or lo > hi,
// step < 1, no family, n = 0).
std::string sweep_config_error(const SweepConfig& c);

// The precisions swept: lo, lo + step, ... below hi, then hi itself (so the
// top of the range is always measured, whatever the step).
std::vector<int> sweep_bits(const SweepConfig& c);

// The least number of significant bits that represents every input number
// of the grasp exactly (the numbers a build rounds: points, normals, mu, or
// cone edges), 0 if they are all zero; -1 if some number is not a binary
// fraction (1/3, mu = 1120/6351), which no precision represents.
int binary_significand_bits(const Grasp& g);

// Called from one thread only, with the number of grasps done so far.
using SweepProgress = std::function<void(std::uint64_t done, std::uint64_t total)>;

// Throws std::invalid_argument with sweep_config_error's message.
SweepResult run_precision_sweep(const SweepConfig& c, const SweepProgress& progress = {});

// The sweep of any set of grasps: grasp_at(i) for i < count, called from
// several threads at once (it must be safe to), each index once.
SweepFamilyResult sweep_grasps(const std::string& name, std::uint64_t count,
                               const std::function<Grasp(std::uint64_t)>& grasp_at, const std::string& kernel,
                               const std::vector<int>& bits, int threads,
                               const std::function<void(std::uint64_t done)>& progress = {});

}  // namespace fc
