#include "kernels/3d/positive_span6.hpp"

// The solver's internal consistency checks cost a large factor and are
// about the solver, not about our input: off, as CGAL's manual advises.
#ifndef CGAL_QP_NO_ASSERTIONS
#define CGAL_QP_NO_ASSERTIONS
#endif
#include <CGAL/Gmpz.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <cstddef>

#include "predicates/number_types.hpp"

namespace fc {

int exact_rank6(const std::vector<Wrench6Q>& w) {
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

}  // namespace

bool zero_is_strictly_positive_combination(const std::vector<Wrench6Q>& w) {
  if (w.empty()) return false;
  // mu_j >= 0 (the default bound), rows: sum_j w_kj mu_j = -sum_j w_kj.
  CGAL::Quadratic_program<CGAL::Gmpz> lp(CGAL::EQUAL, true, CGAL::Gmpz(0), false, CGAL::Gmpz(0));
  std::array<mpz_class, 6> rhs;
  for (std::size_t j = 0; j < w.size(); ++j) {
    const std::array<mpz_class, 6> z = primitive_integer(w[j]);
    for (int k = 0; k < 6; ++k) {
      if (sign(z[k]) != 0) lp.set_a(static_cast<int>(j), k, CGAL::Gmpz(z[k].get_mpz_t()));
      rhs[k] -= z[k];
    }
  }
  for (int k = 0; k < 6; ++k) lp.set_b(k, CGAL::Gmpz(rhs[k].get_mpz_t()));
  // A zero objective: only feasibility is asked. (A zero row k, every
  // w_kj = 0, is the constraint 0 = 0, which the solver accepts.)
  const CGAL::Quadratic_program_solution<CGAL::Gmpz> s = CGAL::solve_nonnegative_linear_program(lp, CGAL::Gmpz());
  return !s.is_infeasible();
}

bool positively_spans_r6(const std::vector<Wrench6Q>& w) {
  return exact_rank6(w) == 6 && zero_is_strictly_positive_combination(w);
}

}  // namespace fc
