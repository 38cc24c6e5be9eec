// The support mapping of the 6D GJK (gjk6.cpp) and of Zheng and Chew's
// iterations (zc6.cpp): the dot products v.w_i of one direction with every
// wrench, the inner loop of both (about two thirds of a GJK run when done
// wrench by wrench). The wrenches are kept coordinate by coordinate (six
// arrays of n) so that the compiler vectorises the loop over wrenches; the
// sums are formed in the same order as a plain dot product, so the values
// are those of (v_0 w_0 + v_1 w_1) + ... term by term.
//
// Storage: on the stack up to three cones of kMaxConeEdges edges (the most a
// Grasp3 has), on the heap beyond. One object per call: thread safe.
#pragma once

#include <cstddef>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/gjk6_simplex.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "predicates/sign.hpp"

namespace fc {

class Wrench6Columns {
 public:
  static constexpr std::size_t kInline = 3 * static_cast<std::size_t>(kMaxConeEdges);

  Wrench6Columns(const Wrench6d* w, std::size_t n) : n_(n) {
    if (n > kInline) heap_.resize(kWrenchDim6 * n);
    double* base = n > kInline ? heap_.data() : inline_;
    for (int c = 0; c < kWrenchDim6; ++c) col_[c] = base + c * n;
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < kWrenchDim6; ++c) col_[c][i] = w[i][c];
  }
  Wrench6Columns(const Wrench6Columns&) = delete;
  Wrench6Columns& operator=(const Wrench6Columns&) = delete;

  std::size_t size() const { return n_; }

  // d[i] = v.w_i for every wrench.
  void dots(const double* v, double* d) const {
    const double v0 = v[0], v1 = v[1], v2 = v[2], v3 = v[3], v4 = v[4], v5 = v[5];
    const double *c0 = col_[0], *c1 = col_[1], *c2 = col_[2], *c3 = col_[3], *c4 = col_[4], *c5 = col_[5];
    for (std::size_t i = 0; i < n_; ++i)
      d[i] = v0 * c0[i] + v1 * c1[i] + v2 * c2[i] + v3 * c3[i] + v4 * c4[i] + v5 * c5[i];
  }

  // The wrench minimising v.w (the first of tied ones) and that value.
  std::size_t argmin(const double* v, double* scratch, double& value) const {
    dots(v, scratch);
    std::size_t best = 0;
    value = scratch[0];
    for (std::size_t i = 1; i < n_; ++i) {
      if (sign(scratch[i] - value) < 0) {
        best = i;
        value = scratch[i];
      }
    }
    return best;
  }

  // max_i v.w_i, the support value of the hull in the direction v.
  double max_dot(const double* v, double* scratch) const {
    dots(v, scratch);
    double h = scratch[0];
    for (std::size_t i = 1; i < n_; ++i)
      if (sign(scratch[i] - h) > 0) h = scratch[i];
    return h;
  }

 private:
  std::size_t n_;
  double* col_[kWrenchDim6];
  double inline_[kWrenchDim6 * kInline];
  std::vector<double> heap_;
};

// A scratch array of one double a wrench, on the stack up to kInline.
class Wrench6Scratch {
 public:
  explicit Wrench6Scratch(std::size_t n) {
    if (n > Wrench6Columns::kInline) heap_.resize(n);
    p_ = n > Wrench6Columns::kInline ? heap_.data() : inline_;
  }
  Wrench6Scratch(const Wrench6Scratch&) = delete;
  Wrench6Scratch& operator=(const Wrench6Scratch&) = delete;
  double* data() { return p_; }

 private:
  double inline_[Wrench6Columns::kInline];
  std::vector<double> heap_;
  double* p_;
};

}  // namespace fc
