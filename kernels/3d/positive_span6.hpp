// Whether a finite set of exact rational vectors positively spans R^6: the
// polyhedral core of the exact 3D reference (kernels/3d/hull_exact3d.hpp).
// Nothing here knows about contacts or cones; it sees wrenches.
//
// Theorem. A finite set W = {w_1..w_n} of R^6 positively spans R^6 (every
// x is a nonnegative combination of the w_j) iff
//   (a) rank W = 6, and
//   (b) 0 = sum_j lambda_j w_j for some lambda with every lambda_j > 0.
// Proof. (=>) A positive span is in particular a linear span, so (a).
// For (b), write -(w_1 + .. + w_n) = sum_j mu_j w_j with mu_j >= 0; then
// sum_j (1 + mu_j) w_j = 0 and every coefficient is >= 1 > 0.
// (<=) Let x be in R^6. By (a), x = sum_j a_j w_j for some reals a_j. With
// lambda from (b), x = sum_j (a_j + t lambda_j) w_j for every real t, and for
// t >= max_j (-a_j / lambda_j) every coefficient is >= 0.
//
// (b) as a linear program: the set of such lambda is a cone (invariant under
// positive scaling), so "lambda_j > 0" may be replaced by "lambda_j >= 1"
// (divide a solution by its smallest coordinate). Substituting
// lambda = 1 + mu gives the standard form: mu >= 0, W mu = -W 1, which CGAL's
// exact simplex (QP_solver) decides without any tolerance.
//
// Both tests are exact, on the wrenches multiplied each by a positive
// rational making it a primitive integer vector (a positive multiple spans
// the same ray, so neither (a) nor (b) changes): (a) first by one exact 6 x 6
// determinant of six wrenches a double QR picks (nonzero proves rank 6),
// else by Gaussian elimination over mpq_class; (b) by
// CGAL::solve_nonnegative_linear_program, with double input and exact type
// CGAL::Gmpzf when every integer fits a double exactly, else CGAL::Gmpz.
#pragma once

#include <gmpxx.h>

#include <array>
#include <vector>

namespace fc {

using Wrench6Q = std::array<mpq_class, 6>;

// rank W, exactly (0..6).
int exact_rank6(const std::vector<Wrench6Q>& w);

// (b): is 0 a strictly positive combination of all of w? (false for an
// empty w: the empty sum has no coefficient to be positive, and an empty set
// spans nothing anyway.)
bool zero_is_strictly_positive_combination(const std::vector<Wrench6Q>& w);

// (a) and (b); (a) first, because it is cheap and rejects flat sets.
bool positively_spans_r6(const std::vector<Wrench6Q>& w);

}  // namespace fc
