// What the two LP kernels (liu, zw) keep of a GLPK problem between calls: the
// problem object itself, of a fixed shape, and its constraint matrix in
// glp_load_matrix's triplet form. Rebuilding only on a change of shape and
// refilling the same buffers keeps GLPK's and our storage allocated. Include
// from their .cpp files only: the public headers stay free of <glpk.h>.
#pragma once

#include <glpk.h>

#include <cstddef>
#include <vector>

namespace fc {

// A GLPK problem of a fixed shape, rebuilt only when the number of wrenches
// changes. Everything else (coefficients, objective) is overwritten on each
// call.
struct GlpkProblem {
  glp_prob* p = nullptr;
  std::size_t n = 0;  // number of wrenches it was built for

  GlpkProblem() = default;
  GlpkProblem(const GlpkProblem&) = delete;  // it owns p
  GlpkProblem& operator=(const GlpkProblem&) = delete;
  ~GlpkProblem() { reset(); }

  void reset() {
    if (p) glp_delete_prob(p);
    p = nullptr;
    n = 0;
  }
  // An empty problem for `wrenches` wrenches, in place of the old one; the
  // caller then gives it its rows, columns and bounds.
  void recreate(std::size_t wrenches) {
    reset();
    p = glp_create_prob();
    n = wrenches;
  }
};

// The nonzero coefficients of a constraint matrix as (row, column, value)
// triplets, 1-based as glp_load_matrix wants them (element 0 is unused).
struct GlpkTriplets {
  std::vector<int> ia, ja;
  std::vector<double> ar;

  void clear() {
    ia.assign(1, 0);
    ja.assign(1, 0);
    ar.assign(1, 0.0);
  }
  void put(int row, int col, double value) {
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(value);
  }
  // Replaces p's constraint matrix by these coefficients.
  void load_into(glp_prob* p) const {
    glp_load_matrix(p, static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  }
};

}  // namespace fc
