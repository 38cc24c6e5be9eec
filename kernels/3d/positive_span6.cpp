#include "kernels/3d/positive_span6.hpp"

// The solver's internal consistency checks cost a large factor and are
// about the solver, not about our input: off, as CGAL's manual advises.
#ifndef CGAL_QP_NO_ASSERTIONS
#define CGAL_QP_NO_ASSERTIONS
#endif
#include <CGAL/Gmpz.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "predicates/number_types.hpp"

namespace fc {

namespace {

// The primitive integer vector on the ray of x: x times the lcm of its
// denominators, divided by the gcd of the resulting numerators (a positive
// factor, so the ray is the same).
std::array<mpz_class, 6> primitive_integer(const Wrench6Q& x) {
  mpz_class l = 1;
  for (const mpq_class& v : x) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v.get_den_mpz_t());
  std::array<mpz_class, 6> z;
  mpz_class g = 0;
  for (int k = 0; k < 6; ++k) {
    z[k] = x[k].get_num() * (l / x[k].get_den());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), z[k].get_mpz_t());
  }
  if (sign(g) != 0)
    for (mpz_class& v : z) mpz_divexact(v.get_mpz_t(), v.get_mpz_t(), g.get_mpz_t());
  return z;
}

using IntegerWrench = std::array<mpz_class, 6>;

// rank by exact Gaussian elimination over the rationals.
int eliminated_rank(const std::vector<Wrench6Q>& w) {
  // Incremental row echelon form: basis[r] has its pivot in column pivot[r]
  // and zeros in the pivot columns of the earlier rows; each wrench is
  // reduced against the basis and joins it if something is left.
  std::array<Wrench6Q, 6> basis;
  std::array<int, 6> pivot{};
  int rank = 0;
  for (const Wrench6Q& x : w) {
    Wrench6Q v = x;
    for (int r = 0; r < rank; ++r) {
      const int c = pivot[r];
      if (sign(v[c]) == 0) continue;
      const mpq_class factor = v[c] / basis[r][c];
      for (int k = 0; k < 6; ++k) v[k] -= factor * basis[r][k];
    }
    int c = 0;
    while (c < 6 && sign(v[c]) == 0) ++c;
    if (c == 6) continue;  // a combination of the basis
    basis[rank] = v;
    pivot[rank] = c;
    if (++rank == 6) break;
  }
  return rank;
}


// A shortcut to rank 6: pick six wrenches by a column-pivoted QR in double
// (a guess, nothing more) and compute the determinant of their primitive
// integer vectors exactly (fraction-free Bareiss elimination over mpz). A
// nonzero 6 x 6 minor proves rank 6; otherwise (a zero determinant, or
// numbers beyond double range) nothing is concluded.
bool nonzero_guessed_minor(const std::vector<IntegerWrench>& z) {
  const Eigen::Index n = static_cast<Eigen::Index>(z.size());
  if (n < 6) return false;
  Eigen::Matrix<double, 6, Eigen::Dynamic> a(6, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    // Each column scaled to its largest entry: pivoting should not prefer a
    // wrench for its integer size.
    double big = 0;
    for (int k = 0; k < 6; ++k) big = std::max(big, std::fabs(z[static_cast<std::size_t>(j)][k].get_d()));
    if (!std::isfinite(big) || sign(big) <= 0) return false;
    for (int k = 0; k < 6; ++k) a(k, j) = z[static_cast<std::size_t>(j)][k].get_d() / big;
  }
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, Eigen::Dynamic>> qr(a);
  std::array<IntegerWrench, 6> m;  // m[r] = row r of the minor = chosen wrench r
  for (int r = 0; r < 6; ++r) m[r] = z[static_cast<std::size_t>(qr.colsPermutation().indices()[r])];
  // Bareiss: after step k, m[i][j] (i, j > k) are the (k+1) x (k+1) minors,
  // divided exactly by the previous pivot; a zero pivot is swapped for a row
  // below it, and none left means the determinant is 0.
  mpz_class previous = 1;
  for (int k = 0; k < 6; ++k) {
    int r = k;
    while (r < 6 && sign(m[r][k]) == 0) ++r;
    if (r == 6) return false;
    std::swap(m[k], m[r]);
    for (int i = k + 1; i < 6; ++i) {
      for (int j = k + 1; j < 6; ++j) {
        m[i][j] = m[i][j] * m[k][k] - m[i][k] * m[k][j];
        mpz_divexact(m[i][j].get_mpz_t(), m[i][j].get_mpz_t(), previous.get_mpz_t());
      }
      m[i][k] = 0;
    }
    previous = m[k][k];
  }
  return true;
}

// The LP of (b) on primitive integer wrenches. When every coordinate has at
// most 53 bits the doubles hold them exactly and CGAL's recommended pairing
// for double input, exact type Gmpzf, is used (measured about twice as fast
// as Gmpz on the tests' grasps); otherwise Gmpz throughout. Both are exact.
template <class NT, class ET, class Convert>
bool feasible(const std::vector<IntegerWrench>& z, Convert convert) {
  // mu_j >= 0 (the default bound), rows: sum_j w_kj mu_j = -sum_j w_kj.
  CGAL::Quadratic_program<NT> lp(CGAL::EQUAL, true, NT(0), false, NT(0));
  std::array<mpz_class, 6> rhs;
  for (std::size_t j = 0; j < z.size(); ++j)
    for (int k = 0; k < 6; ++k) {
      if (sign(z[j][k]) != 0) lp.set_a(static_cast<int>(j), k, convert(z[j][k]));
      rhs[k] -= z[j][k];
    }
  for (int k = 0; k < 6; ++k) lp.set_b(k, convert(rhs[k]));
  // A zero objective: only feasibility is asked. (A zero row k, every
  // w_kj = 0, is the constraint 0 = 0, which the solver accepts.)
  //
  // Pricing is exact partial Dantzig, never the default. With double input
  // the default is the *filtered* partial Dantzig strategy, and CGAL 5.5
  // answered "infeasible" with it on a feasible degenerate program (a fuzz
  // finding: corpus/regression/hull_exact3d_pricing.grasps3, whose verdict
  // an independent rational simplex and an explicit positive combination
  // confirm); exact Dantzig, Bland and Gmpz input all solve it. Pricing only
  // picks the entering column, so the exact strategy costs a little speed
  // and no correctness.
  CGAL::Quadratic_program_options options;
  options.set_pricing_strategy(CGAL::QP_PARTIAL_DANTZIG);
  return !CGAL::solve_nonnegative_linear_program(lp, ET(), options).is_infeasible();
}

bool fits_double(const std::vector<IntegerWrench>& z) {
  // The right-hand sides are sums of up to z.size() coordinates: keep room.
  const std::size_t room = 53 - static_cast<std::size_t>(std::ilogb(static_cast<double>(z.size()) + 1)) - 1;
  for (const IntegerWrench& x : z)
    for (const mpz_class& v : x)
      if (mpz_sizeinbase(v.get_mpz_t(), 2) > room) return false;
  return true;
}

std::vector<IntegerWrench> primitive_integers(const std::vector<Wrench6Q>& w) {
  std::vector<IntegerWrench> z;
  z.reserve(w.size());
  for (const Wrench6Q& x : w) z.push_back(primitive_integer(x));
  return z;
}

bool strictly_positive_zero(const std::vector<IntegerWrench>& z) {
  if (z.empty()) return false;
  if (fits_double(z)) return feasible<double, CGAL::Gmpzf>(z, [](const mpz_class& v) { return v.get_d(); });
  return feasible<CGAL::Gmpz, CGAL::Gmpz>(z, [](const mpz_class& v) { return CGAL::Gmpz(v.get_mpz_t()); });
}

}  // namespace

int exact_rank6(const std::vector<Wrench6Q>& w) {
  if (nonzero_guessed_minor(primitive_integers(w))) return 6;
  return eliminated_rank(w);
}

bool zero_is_strictly_positive_combination(const std::vector<Wrench6Q>& w) {
  return strictly_positive_zero(primitive_integers(w));
}

bool positively_spans_r6(const std::vector<Wrench6Q>& w) {
  const std::vector<IntegerWrench> z = primitive_integers(w);
  const bool rank6 = nonzero_guessed_minor(z) || eliminated_rank(w) == 6;
  return rank6 && strictly_positive_zero(z);
}

}  // namespace fc
