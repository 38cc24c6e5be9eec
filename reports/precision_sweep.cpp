#include "reports/precision_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>

#include "kernels/registry.hpp"
#include "support/parallel.hpp"

namespace fc {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Grasps a work item: enough to amortise building one Classifier per
// precision (a std::function each), few enough that the dynamic schedule
// still balances two threads on a family of a few hundred grasps.
constexpr std::uint64_t kChunk = 8;

constexpr int kMinBits = 2, kMaxBits = 100000;  // parse_precision's range for mpfr:BITS

PrecisionChoice mpfr_at(int bits) {
  PrecisionChoice p;
  p.kind = PrecisionChoice::Kind::Mpfr;
  p.bits = bits;
  return p;
}

PrecisionChoice exact_precision() {
  PrecisionChoice p;
  p.kind = PrecisionChoice::Kind::Exact;
  return p;
}

// Significant bits of q's binary expansion (odd part of the numerator), or
// -1 if the denominator is not a power of two.
int significant_bits(const mpq_class& q) {
  if (sgn(q) == 0) return 0;
  if (mpz_popcount(q.get_den_mpz_t()) != 1) return -1;  // canonical: the denominator is positive
  // Trailing zeros are the same for x and -x, so scan1 is sign-blind here.
  const mpz_srcptr num = q.get_num_mpz_t();
  return static_cast<int>(mpz_sizeinbase(num, 2) - mpz_scan1(num, 0));
}

std::string mpfr_kernels() {
  std::string out;
  for (const KernelInfo& k : kernel_catalog())
    if (k.any_mpfr) out += (out.empty() ? "" : ", ") + k.name;
  return out;
}

// Per-item counts, merged into the family's result under a lock.
struct Tally {
  std::vector<SweepPoint> points;
  std::uint64_t exact_force_closure = 0, binary_input_grasps = 0, upper_half_wrong_grasps = 0;
  int max_significand_bits = 0;
  double exact_seconds = 0;
};

void merge(Tally& into, const Tally& from) {
  for (std::size_t k = 0; k < into.points.size(); ++k) {
    SweepPoint& a = into.points[k];
    const SweepPoint& b = from.points[k];
    a.errors += b.errors;
    a.false_force_closure += b.false_force_closure;
    a.missed_force_closure += b.missed_force_closure;
    a.no_verdict += b.no_verdict;
    a.exact_inputs += b.exact_inputs;
    a.errors_exact_inputs += b.errors_exact_inputs;
    a.kernel_seconds += b.kernel_seconds;
    // The least indices overall, whatever order the items finish in.
    a.wrong_examples.insert(a.wrong_examples.end(), b.wrong_examples.begin(), b.wrong_examples.end());
    std::sort(a.wrong_examples.begin(), a.wrong_examples.end());
    if (a.wrong_examples.size() > kSweepWrongExamples) a.wrong_examples.resize(kSweepWrongExamples);
  }
  into.exact_force_closure += from.exact_force_closure;
  into.binary_input_grasps += from.binary_input_grasps;
  into.upper_half_wrong_grasps += from.upper_half_wrong_grasps;
  into.max_significand_bits = std::max(into.max_significand_bits, from.max_significand_bits);
  into.exact_seconds += from.exact_seconds;
}

}  // namespace

std::string sweep_config_error(const SweepConfig& c) {
  const KernelInfo* k = find_kernel(c.kernel);
  if (!k) return "unknown kernel '" + c.kernel + "' (known: " + kernel_names() + ")";
  if (!k->any_mpfr)
    return "kernel '" + c.kernel + "' has no MPFR build, so it cannot be swept (kernels with mpfr:BITS: " +
           mpfr_kernels() + ")";
  if (c.bits_lo < kMinBits || c.bits_hi > kMaxBits || c.bits_lo > c.bits_hi)
    return "bad bit range " + std::to_string(c.bits_lo) + ".." + std::to_string(c.bits_hi) +
           ": need 2 <= LO <= HI <= 100000";
  if (c.bits_step < 1) return "bad step " + std::to_string(c.bits_step) + ": need an integer >= 1";
  if (c.families.empty()) return "no family to sweep";
  if (c.n == 0) return "n must be at least 1";
  return "";
}

std::vector<int> sweep_bits(const SweepConfig& c) {
  std::vector<int> out;
  if (c.bits_step < 1 || c.bits_lo > c.bits_hi) return out;
  for (long long b = c.bits_lo; b < c.bits_hi; b += c.bits_step) out.push_back(static_cast<int>(b));
  out.push_back(c.bits_hi);
  return out;
}

int binary_significand_bits(const Grasp& g) {
  int most = 0;
  for (const Contact& c : g.contacts) {
    const bool cone = c.form == Contact::Form::Cone;
    const mpq_class* numbers[] = {&c.x, &c.y, cone ? &c.lx : &c.nx, cone ? &c.ly : &c.ny,
                                  cone ? &c.rx : &c.mu, cone ? &c.ry : nullptr};
    for (const mpq_class* q : numbers) {
      if (!q) continue;
      const int b = significant_bits(*q);
      if (b < 0) return -1;
      most = std::max(most, b);
    }
  }
  return most;
}

SweepFamilyResult sweep_grasps(const std::string& name, std::uint64_t count,
                               const std::function<Grasp(std::uint64_t)>& grasp_at, const std::string& kernel,
                               const std::vector<int>& bits, int threads,
                               const std::function<void(std::uint64_t done)>& progress) {
  const KernelInfo* info = find_kernel(kernel);
  if (!info || !info->any_mpfr)
    throw std::invalid_argument("sweep_grasps: kernel '" + kernel + "' has no MPFR build");
  for (int b : bits)
    if (b < kMinBits || b > kMaxBits) throw std::invalid_argument("sweep_grasps: bits out of 2..100000");

  const auto t0 = Clock::now();
  const int upper_from = upper_half_from(bits);
  Tally total;
  total.points.resize(bits.size());
  std::mutex merge_mutex;
  std::atomic<std::uint64_t> done{0};
  const std::size_t items = static_cast<std::size_t>((count + kChunk - 1) / kChunk);
  parallel_sum(
      items, resolve_thread_count(threads),
      [&](std::size_t item) -> std::uint64_t {
        // A Classifier keeps counters, so none is shared between threads;
        // the MPFR precision is thread-local and set by each call
        // (kernels/registry.cpp), so one per precision is all it takes.
        std::vector<Classifier> builds;
        builds.reserve(bits.size());
        for (int b : bits) builds.emplace_back(kernel, mpfr_at(b));
        Classifier reference("hull-exact", exact_precision());
        Tally local;
        local.points.resize(bits.size());
        const std::uint64_t begin = item * kChunk, end = std::min<std::uint64_t>(count, begin + kChunk);
        for (std::uint64_t i = begin; i < end; ++i) {
          const Grasp g = grasp_at(i);
          const auto te = Clock::now();
          const bool exact = reference.classify(g) == Verdict::ForceClosure;
          auto tk = Clock::now();
          local.exact_seconds += seconds_between(te, tk);
          local.exact_force_closure += exact;
          const int needed = binary_significand_bits(g);
          if (needed >= 0) {
            ++local.binary_input_grasps;
            local.max_significand_bits = std::max(local.max_significand_bits, needed);
          }
          bool wrong_in_upper_half = false;
          for (std::size_t k = 0; k < bits.size(); ++k) {
            Verdict v = Verdict::Undecided;
            try {
              v = builds[k].classify(g);
            } catch (const std::domain_error&) {  // MpfrNumber's sign of a NaN: no verdict
            }
            const auto after = Clock::now();
            SweepPoint& p = local.points[k];
            p.kernel_seconds += seconds_between(tk, after);
            tk = after;
            const bool unrounded = needed >= 0 && needed <= bits[k];
            p.exact_inputs += unrounded;
            const bool wrong = v == Verdict::Undecided || (v == Verdict::ForceClosure) != exact;
            if (!wrong) continue;
            wrong_in_upper_half = wrong_in_upper_half || bits[k] >= upper_from;
            ++p.errors;
            p.errors_exact_inputs += unrounded;
            if (v == Verdict::Undecided)
              ++p.no_verdict;
            else if (exact)
              ++p.missed_force_closure;
            else
              ++p.false_force_closure;
            if (p.wrong_examples.size() < kSweepWrongExamples) p.wrong_examples.push_back(i);
          }
          local.upper_half_wrong_grasps += wrong_in_upper_half;
        }
        {
          std::lock_guard<std::mutex> lock(merge_mutex);
          merge(total, local);
        }
        done.fetch_add(end - begin, std::memory_order_relaxed);
        return 0;
      },
      [&] {
        if (progress) progress(done.load(std::memory_order_relaxed));
      });

  SweepFamilyResult out;
  out.name = name;
  out.grasps = count;
  out.exact_force_closure = total.exact_force_closure;
  out.binary_input_grasps = total.binary_input_grasps;
  out.upper_half_wrong_grasps = total.upper_half_wrong_grasps;
  out.max_significand_bits = total.max_significand_bits;
  out.exact_seconds = total.exact_seconds;
  out.points = std::move(total.points);
  for (std::size_t k = 0; k < bits.size(); ++k) {
    out.points[k].bits = bits[k];
    out.points[k].grasps = count;
  }
  out.wall_seconds = seconds_between(t0, Clock::now());
  if (progress) progress(count);
  return out;
}

SweepResult run_precision_sweep(const SweepConfig& c, const SweepProgress& progress) {
  const std::string why = sweep_config_error(c);
  if (!why.empty()) throw std::invalid_argument(why);
  SweepResult r;
  r.config = c;
  r.bits = sweep_bits(c);
  r.threads = resolve_thread_count(c.threads);
  const auto t0 = Clock::now();
  const std::uint64_t total = c.n * c.families.size();
  std::uint64_t before = 0;
  for (const FamilySpec& spec : c.families) {
    std::function<void(std::uint64_t)> report;
    if (progress) report = [&](std::uint64_t done) { progress(before + done, total); };
    SweepFamilyResult f = sweep_grasps(
        spec.name(), c.n, [&](std::uint64_t i) { return corpus_grasp(spec, c.seed, i); }, c.kernel, r.bits,
        r.threads, report);
    f.family = spec;
    r.families.push_back(std::move(f));
    before += c.n;
  }
  r.wall_seconds = seconds_between(t0, Clock::now());
  return r;
}

}  // namespace fc
