// libFuzzer harness: the precision policies of the 3D reduction kernels
// agree on every spatial grasp the bytes can state. The bytes become a
// `.grasps3` line (grasp3_line_from_bytes.hpp) that goes through the 3D
// reader, which must accept it exactly when the line is valid (restated there
// independently) and then hold exactly the numbers stated; on every grasp it
// accepts, for ns3 and ns3-hom:
//
//   filtered == exact                      (filtered claims to be always right)
//   interval == exact unless undecided     (interval never contradicts the truth)
//   double and mpfr at 2..128 bits run     (their verdicts may be wrong; they
//                                           must not crash or invoke UB)
//
// and no evaluation writes CORE's Core_Diagnostics file; exact ns3 == exact ns3-hom (the same reduction, two planar tests that
// are both exact-correct). On a ScaledSmall input the exact verdict must not
// change when positions and directions are scaled by powers of two.
//
// A violation prints the line and aborts, which libFuzzer reports as a crash
// and saves as an input to reproduce it with.
#include <sys/stat.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include "corpus/3d/grasp3.hpp"
#include "corpus/3d/grasps3_io.hpp"
#include "fuzz/harnesses/grasp3_line_from_bytes.hpp"
#include "fuzz/harnesses/plain_gmp_allocator.hpp"
#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/ns3.hpp"
#include "predicates/precision.hpp"

namespace {

using fc::Verdict;

thread_local const std::string* current_line = nullptr;

[[noreturn]] void violation(const std::string& what) {
  std::fprintf(stderr, "\n*** verdict3_agreement_fuzzer: %s\n*** line: %s\n", what.c_str(),
               current_line ? current_line->c_str() : "(none)");
  std::abort();
}

void require(bool ok, const std::string& what) {
  if (!ok) violation(what);
}

std::string verdict_name(Verdict v) { return std::string(1, fc::verdict_char(v)); }

// CORE::Expr reports trouble (a divisor whose double estimate is 0, an
// underflowed estimate) by appending to `Core_Diagnostics` in the working
// directory, and may exit. A kernel does no I/O, so a file that appears or
// grows during an evaluation is a violation; its size is taken at start-up
// (an old file from an earlier run is left alone).
long long core_diagnostics_size() {
  struct stat st;
  return ::stat("Core_Diagnostics", &st) == 0 ? static_cast<long long>(st.st_size) : -1;
}
long long core_diagnostics_baseline = -1;
// FC_FUZZ_ALLOW_CORE_DIAGNOSTICS=1 looks past this finding (to search for
// others while it is open); the default, and CI, enforce it.
bool allow_core_diagnostics = false;

void require_core_quiet(const char* kernel, const char* policy) {
  if (allow_core_diagnostics) return;
  const long long now = core_diagnostics_size();
  if (now != core_diagnostics_baseline)
    violation(std::string(kernel) + " under " + policy + ": CORE wrote to Core_Diagnostics in the working directory");
}

template <class Kernel>
Verdict check_policies(const char* name, const Kernel& kernel, const fc::Grasp3& g, int mpfr_bits) {
  using namespace fc::precision;
  const Verdict exact = fc::evaluate3<Exact>(kernel, g);
  require_core_quiet(name, "exact");
  const Verdict filtered = fc::evaluate3<Filtered>(kernel, g);
  require_core_quiet(name, "filtered");
  require(filtered == exact, std::string(name) + ": filtered says " + verdict_name(filtered) +
                                 ", exact says " + verdict_name(exact));
  const Verdict interval = fc::evaluate3<Interval>(kernel, g);
  require(interval == Verdict::Undecided || interval == exact,
          std::string(name) + ": interval says " + verdict_name(interval) + ", exact says " + verdict_name(exact));
  (void)fc::evaluate3<Double>(kernel, g);
  fc::MpfrNumber<0>::set_precision(mpfr_bits);
  try {
    (void)fc::evaluate3<Mpfr<0>>(kernel, g);
  } catch (const std::domain_error&) {
    // A NaN in an MPFR build: the number type refuses to guess a sign, as
    // predicates/mpfr_number.hpp documents.
  }
  return exact;
}

Verdict check_both_kernels(const fc::Grasp3& g, int mpfr_bits) {
  const Verdict ns = check_policies("ns3", fc::Ns3Kernel{}, g, mpfr_bits);
  const Verdict hom = check_policies("ns3-hom", fc::Ns3HomogeneousKernel{}, g, mpfr_bits);
  require(ns == hom, "exact ns3 says " + verdict_name(ns) + ", exact ns3-hom says " + verdict_name(hom));
  return hom;
}

bool same_value(const mpq_class& a, const std::optional<mpq_class>& b) { return b && a == *b; }

bool holds_numbers(const fc::Grasp3& g, const fc::fuzz::DecodedGrasp3Line& d) {
  const std::size_t per = d.per_contact();
  auto same3 = [&](const fc::Vec3Q& v, std::size_t at) {
    return same_value(v[0], d.numbers[at].value) && same_value(v[1], d.numbers[at + 1].value) &&
           same_value(v[2], d.numbers[at + 2].value);
  };
  for (std::size_t c = 0; c < 3; ++c) {
    const fc::Contact3& k = g.contacts[c];
    if (!same3(k.p, c * per)) return false;
    if (d.kind == fc::fuzz::Line3Kind::Circular) {
      if (k.form != fc::Contact3::Form::Circular || !same3(k.n, c * per + 3) || !same_value(k.mu, d.numbers[18].value))
        return false;
    } else {
      if (k.form != fc::Contact3::Form::Polyhedral || k.edges.size() != d.edges) return false;
      for (std::size_t e = 0; e < d.edges; ++e)
        if (!same3(k.edges[e], c * per + 3 + 3 * e)) return false;
    }
  }
  return !g.expected;
}

// A line may state numbers like 1e99999 (330,000 bits; text mode, or the
// binary mode's extreme exponents): their
// exact verdicts are right but take minutes under the sanitizers, past the
// harness's timeout, and say nothing the reader checks and the `scaled`
// families (powers of two up to 2^+-700, in binary mode and in campaigns)
// do not. So the kernels run only on grasps whose every numerator and
// denominator has at most this many bits; the reader is checked on all.
constexpr std::size_t kMaxKernelBits = 4096;

bool small_enough_for_kernels(const fc::Grasp3& g) {
  auto fits = [](const mpq_class& q) {
    return mpz_sizeinbase(q.get_num_mpz_t(), 2) <= kMaxKernelBits &&
           mpz_sizeinbase(q.get_den_mpz_t(), 2) <= kMaxKernelBits;
  };
  auto fits3 = [&](const fc::Vec3Q& v) { return fits(v[0]) && fits(v[1]) && fits(v[2]); };
  for (const fc::Contact3& c : g.contacts) {
    if (!fits3(c.p) || !fits3(c.n) || !fits(c.mu)) return false;
    for (const fc::Vec3Q& e : c.edges)
      if (!fits3(e)) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fc::fuzz::use_plain_allocator_for_gmp();
  core_diagnostics_baseline = core_diagnostics_size();
  const char* allow = std::getenv("FC_FUZZ_ALLOW_CORE_DIAGNOSTICS");
  allow_core_diagnostics = allow && std::string(allow) == "1";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fc::fuzz::DecodedGrasp3Line d = fc::fuzz::decode_grasp3_line(data, size);
  const std::string line = d.line();
  current_line = &line;

  std::string why;
  bool blank = true;
  const std::optional<fc::Grasp3> g = fc::parse_grasp3_line(line, &why, &blank);
  if (d.text_mode) {
    // The reader alone decides; a refusal must still say why.
    require(g || blank || !why.empty(), "the reader rejected a line without a reason");
    if (g && small_enough_for_kernels(*g)) (void)check_both_kernels(*g, d.mpfr_bits);
    current_line = nullptr;
    return 0;
  }
  if (!fc::fuzz::states_valid_grasp3(d)) {
    require(!g, "the reader accepted a line with a non-finite number or an invalid contact");
    require(!blank && !why.empty(), "the reader rejected a line without a reason");
    current_line = nullptr;
    return 0;
  }
  require(g.has_value(), "the reader rejected a valid line: " + why);
  require(holds_numbers(*g, d), "the reader's grasp differs from the numbers the line states");
  if (!small_enough_for_kernels(*g)) {
    current_line = nullptr;
    return 0;
  }

  const Verdict exact = check_both_kernels(*g, d.mpfr_bits);

  if (d.mode == fc::fuzz::NumberMode::ScaledSmall) {
    const std::string unscaled_line = d.unscaled_line();
    const std::optional<fc::Grasp3> u = fc::parse_grasp3_line(unscaled_line, &why);
    require(u.has_value(), "the reader rejected the unscaled line: " + why + " (" + unscaled_line + ")");
    const Verdict unscaled = fc::evaluate3<fc::precision::Exact>(fc::Ns3HomogeneousKernel{}, *u);
    require_core_quiet("ns3-hom", "exact (unscaled line)");
    require(unscaled == exact, "scaling by 2^" + std::to_string(d.position_exponent) + " (positions) and 2^" +
                                   std::to_string(d.direction_exponent) + " (directions) changed exact ns3-hom from " +
                                   verdict_name(unscaled) + " to " + verdict_name(exact) + " (unscaled: " +
                                   unscaled_line + ")");
  }
  current_line = nullptr;
  return 0;
}
