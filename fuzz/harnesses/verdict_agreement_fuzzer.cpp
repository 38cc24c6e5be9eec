// libFuzzer harness: the precision policies agree on every grasp the bytes
// can state. The bytes become a `.grasps` line
// (grasp_line_from_bytes.hpp) that goes through the reader, so non-finite
// numbers and invalid contacts are turned away exactly as in a corpus file;
// on every grasp the reader accepts, for each of ns, ns-hom, bm, llc, gjk:
//
//   filtered == exact                      (filtered claims to be always right)
//   interval == exact unless undecided     (interval never contradicts the truth)
//   double and mpfr at 2..128 bits run     (their verdicts may be wrong; they
//                                           must not crash or invoke UB)
//
// and across kernels exact(ns) == exact(ns-hom) == exact(bm): three methods
// that are exact-correct (llc and gjk are not: their exact answers have known
// flaws, so they are only held to their own exact build). ns-hom's exact
// build runs on integer-scaled input; its rational build must agree. On a
// ScaledSmall input the exact verdict must not change when positions and
// directions are scaled by powers of two.
//
// A violation prints the line and aborts, which libFuzzer reports as a crash
// and saves as an input to reproduce it with.
#include <CGAL/FPU.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include "corpus/grasp.hpp"
#include "corpus/grasps_io.hpp"
#include "fuzz/harnesses/plain_gmp_allocator.hpp"
#include "fuzz/harnesses/grasp_line_from_bytes.hpp"
#include "kernels/bm/bm.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/gjk/gjk.hpp"
#include "kernels/llc/llc.hpp"
#include "kernels/ns/ns.hpp"
#include "predicates/precision.hpp"

namespace {

using fc::Verdict;

// The line under test, for the message of a failed requirement.
thread_local const std::string* current_line = nullptr;

[[noreturn]] void violation(const std::string& what) {
  std::fprintf(stderr, "\n*** verdict_agreement_fuzzer: %s\n*** line: %s\n", what.c_str(),
               current_line ? current_line->c_str() : "(none)");
  std::abort();
}

void require(bool ok, const std::string& what) {
  if (!ok) violation(what);
}

std::string verdict_name(Verdict v) { return std::string(1, fc::verdict_char(v)); }

// One kernel under every policy; returns its exact verdict.
template <class Kernel>
Verdict check_policies(const char* name, const Kernel& kernel, const fc::Grasp& g, int mpfr_bits) {
  using namespace fc::precision;
  const Verdict exact = fc::Evaluate<Exact>::run(kernel, g);
  const Verdict filtered = fc::Evaluate<Filtered>::run(kernel, g);
  require(filtered == exact, std::string(name) + ": filtered says " + verdict_name(filtered) +
                                 ", exact says " + verdict_name(exact));
  const Verdict interval = fc::Evaluate<Interval>::run(kernel, g);
  require(interval == Verdict::Undecided || interval == exact,
          std::string(name) + ": interval says " + verdict_name(interval) + ", exact says " + verdict_name(exact));
  (void)fc::Evaluate<Double>::run(kernel, g);
  fc::MpfrNumber<0>::set_precision(mpfr_bits);
  try {
    (void)fc::Evaluate<Mpfr<0>>::run(kernel, g);
  } catch (const std::domain_error&) {
    // A NaN in an MPFR build (0/0 in a kernel that divides): the number type
    // refuses to guess a sign, as predicates/mpfr_number.hpp documents.
  }
  return exact;
}

fc::Verdict check_all_kernels(const fc::Grasp& g, int mpfr_bits) {
  const Verdict ns = check_policies("ns", fc::NsKernel{}, g, mpfr_bits);
  const Verdict ns_hom = check_policies("ns-hom", fc::NsHomogeneousKernel{}, g, mpfr_bits);
  const Verdict bm = check_policies("bm", fc::BmKernel{}, g, mpfr_bits);
  (void)check_policies("llc", fc::LlcKernel{}, g, mpfr_bits);
  (void)check_policies("gjk", fc::GjkKernel{}, g, mpfr_bits);

  require(ns == ns_hom, "exact ns says " + verdict_name(ns) + ", exact ns-hom says " + verdict_name(ns_hom));
  require(bm == ns_hom, "exact bm says " + verdict_name(bm) + ", exact ns-hom says " + verdict_name(ns_hom));
  const Verdict ns_hom_rational =
      fc::verdict(fc::NsHomogeneousKernel{}(fc::to_cone_grasp<fc::Rational>(g)));
  require(ns_hom_rational == ns_hom, "ns-hom on rationals says " + verdict_name(ns_hom_rational) +
                                         ", on integer-scaled input " + verdict_name(ns_hom));
  return ns_hom;
}

bool same_value(const mpq_class& a, const std::optional<mpq_class>& b) { return b && a == *b; }

// The grasp the reader made holds exactly the numbers the bytes stated.
bool holds_numbers(const fc::Grasp& g, const fc::fuzz::DecodedGraspLine& d) {
  const std::size_t per = fc::fuzz::per_contact(d.kind);
  for (std::size_t c = 0; c < 3; ++c) {
    const fc::Contact& k = g.contacts[c];
    auto n = [&](std::size_t field) -> const std::optional<mpq_class>& { return d.numbers[c * per + field].value; };
    if (!same_value(k.x, n(0)) || !same_value(k.y, n(1))) return false;
    if (d.kind == fc::fuzz::LineKind::Cone) {
      if (k.form != fc::Contact::Form::Cone) return false;
      if (!same_value(k.lx, n(2)) || !same_value(k.ly, n(3)) || !same_value(k.rx, n(4)) || !same_value(k.ry, n(5)))
        return false;
    } else {
      if (k.form != fc::Contact::Form::Normal) return false;
      if (!same_value(k.nx, n(2)) || !same_value(k.ny, n(3))) return false;
      const auto& mu = d.kind == fc::fuzz::LineKind::Mus ? n(4) : d.numbers[12].value;
      if (!same_value(k.mu, mu)) return false;
    }
  }
  return !g.expected;
}

// With GCC, CGAL's intervals need -frounding-math; clang has no working
// equivalent here and relies on CGAL's own barriers against constant folding.
// Check once, on values the compiler cannot see, that upward rounding really
// happens; the agreement checks then test it on every input.
void check_interval_rounding() {
  volatile double one = 1.0, three = 3.0, tenth = 0.1;
  fc::Interval third, square;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    third = fc::Interval(one) / fc::Interval(three);
    square = fc::Interval(tenth) * fc::Interval(tenth);
  }
  const mpq_class exact_third(1, 3);
  const mpq_class exact_square = mpq_class(tenth) * mpq_class(tenth);
  if (!(third.inf() < third.sup() && mpq_class(third.inf()) < exact_third && exact_third < mpq_class(third.sup()) &&
        square.inf() < square.sup() && mpq_class(square.inf()) < exact_square &&
        exact_square < mpq_class(square.sup()))) {
    std::fprintf(stderr, "verdict_agreement_fuzzer: CGAL intervals are not rounded outward in this build\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fc::fuzz::use_plain_allocator_for_gmp();
  check_interval_rounding();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fc::fuzz::DecodedGraspLine d = fc::fuzz::decode_grasp_line(data, size);
  const std::string line = d.line();
  current_line = &line;

  std::string why;
  bool blank = true;
  const std::optional<fc::Grasp> g = fc::parse_grasp_line(line, &why, &blank);
  if (!fc::fuzz::states_valid_grasp(d)) {
    require(!g, "the reader accepted a line with a non-finite number or an invalid contact");
    require(!blank && !why.empty(), "the reader rejected a line without a reason");
    current_line = nullptr;
    return 0;
  }
  require(g.has_value(), "the reader rejected a valid line: " + why);
  require(holds_numbers(*g, d), "the reader's grasp differs from the numbers the line states");

  const Verdict exact = check_all_kernels(*g, d.mpfr_bits);

  if (d.mode == fc::fuzz::NumberMode::ScaledSmall) {
    const std::string unscaled_line = d.unscaled_line();
    const std::optional<fc::Grasp> u = fc::parse_grasp_line(unscaled_line, &why);
    require(u.has_value(), "the reader rejected the unscaled line: " + why + " (" + unscaled_line + ")");
    const Verdict unscaled = fc::Evaluate<fc::precision::Exact>::run(fc::NsHomogeneousKernel{}, *u);
    require(unscaled == exact, "scaling by 2^" + std::to_string(d.position_exponent) + " (positions) and 2^" +
                                   std::to_string(d.direction_exponent) + " (directions) changed exact ns-hom from " +
                                   verdict_name(unscaled) + " to " + verdict_name(exact) + " (unscaled: " +
                                   unscaled_line + ")");
  }
  current_line = nullptr;
  return 0;
}
