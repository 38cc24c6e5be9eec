#include "reports/precision_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>
#include <stdexcept>

#include "kernels/registry.hpp"
#include "support/parallel.hpp"
#include "support/text_formats.hpp"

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

bool is_exact_degeneracy(const std::optional<FamilySpec>& f) {
  if (!f) return false;
  switch (f->family) {
    case CorpusFamily::Infinity:
    case CorpusFamily::Collinear:
    case CorpusFamily::Copunctual:
    case CorpusFamily::Boundary: return true;
    default: return false;
  }
}

int near_exponent(const std::optional<FamilySpec>& f) {
  return f && f->family == CorpusFamily::Near ? f->near_exponent : 0;
}

std::string family_description(const std::optional<FamilySpec>& f) {
  if (!f) return "grasps given by the caller";
  if (is_exact_degeneracy(f)) return "an exact degeneracy";
  switch (f->family) {
    case CorpusFamily::Near:
      return f->near_exponent > 0
                 ? "every grasp moved by exactly 2^-" + std::to_string(f->near_exponent) +
                       " (relative) off an exact degeneracy"
                 : "moves of one ulp or of 2^-k, k from 8 to 52, off an exact degeneracy: mixed sizes";
    case CorpusFamily::Scaled: return "other families scaled by powers of two, 2^-700 to 2^700";
    case CorpusFamily::Generic: return "the control: no planted degeneracy";
    default: return "";
  }
}

// "0", "0.05% (1)", "12.3% (247)".
std::string rate_text(std::uint64_t errors, std::uint64_t grasps) {
  if (errors == 0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g%% (%llu)", 100.0 * static_cast<double>(errors) / static_cast<double>(grasps),
                static_cast<unsigned long long>(errors));
  return buf;
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string range_text(const SweepResult& r) {
  std::string s = std::to_string(r.config.bits_lo) + ".." + std::to_string(r.config.bits_hi);
  if (r.config.bits_step != 1) s += " step " + std::to_string(r.config.bits_step);
  return s;
}

// The short form of a curve for the summary table and the legend.
std::string curve_label(const SweepFamilyResult& f) {
  const CurveSummary c = summarize_curve(f);
  auto pct = [&](std::uint64_t e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", 100.0 * static_cast<double>(e) / static_cast<double>(f.grasps));
    return std::string(buf);
  };
  switch (c.kind) {
    case CurveSummary::Kind::ZeroThroughout: return "0 throughout";
    case CurveSummary::Kind::Flat: return "flat at " + pct(f.points.front().errors) + "%";
    case CurveSummary::Kind::ReachesZero: return "0 from " + std::to_string(c.zero_from_bits) + " bits";
    case CurveSummary::Kind::NeverZero: {
      const std::string band = pct(c.upper_min_errors) + "-" + pct(c.upper_max_errors) + "%";
      return f.points.front().errors <= c.upper_max_errors ? "never 0, level " + band
                                     : "never 0, falls to " + band + " by " + std::to_string(c.level_from_bits) + " bits";
    }
  }
  return "?";
}

// "K + 5", "K - 2": where a near:K curve does something, relative to K.
std::string relative_to_k(int bits, int k) {
  const int d = bits - k;
  return "K " + std::string(d < 0 ? "- " : "+ ") + std::to_string(std::abs(d));
}

std::string family_sentence(const SweepFamilyResult& f) {
  const CurveSummary c = summarize_curve(f);
  const SweepPoint& first = f.points.front();
  const SweepPoint& last = f.points.back();
  const int lo = first.bits, hi = last.bits;
  std::string s = "- **" + f.name + "** (" + family_description(f.family) + "): ";
  switch (c.kind) {
    case CurveSummary::Kind::ZeroThroughout:
      s += "no error at any precision from " + std::to_string(lo) + " to " + std::to_string(hi) + " bits.";
      break;
    case CurveSummary::Kind::Flat:
      s += "flat: " + rate_text(first.errors, f.grasps) + " at every precision from " + std::to_string(lo) + " to " +
           std::to_string(hi) + " bits.";
      break;
    case CurveSummary::Kind::ReachesZero: {
      s += "falls from " + rate_text(first.errors, f.grasps) + " at " + std::to_string(lo) + " bits to zero at " +
           std::to_string(c.zero_from_bits) + " bits and stays zero up to " + std::to_string(hi);
      const int k = near_exponent(f.family);
      if (k > 0) s += " (" + relative_to_k(c.zero_from_bits, k) + ")";
      if (c.rises > 0)
        s += ", not monotonically (the count goes up at " + std::to_string(c.rises) + " of the " +
             std::to_string(f.points.size() - 1) + " steps)";
      s += ".";
      break;
    }
    case CurveSummary::Kind::NeverZero: {
      s += "does not reach zero: " + rate_text(first.errors, f.grasps) + " at " + std::to_string(lo) + " bits, " +
           rate_text(last.errors, f.grasps) + " at " + std::to_string(hi) + " bits; over the upper half (" +
           std::to_string(c.upper_from_bits) + ".." + std::to_string(hi) + " bits) ";
      if (c.upper_min_errors == c.upper_max_errors)
        s += "constant at " + rate_text(c.upper_min_errors, f.grasps);
      else
        s += "between " + rate_text(c.upper_min_errors, f.grasps) + " and " + rate_text(c.upper_max_errors, f.grasps);
      if (first.errors <= c.upper_max_errors) {
        s += "; the count at " + std::to_string(lo) + " bits is already inside that band: a level curve";
        if (c.level_from_bits > lo) {
          std::uint64_t most = 0;
          int at = lo;
          for (const SweepPoint& p : f.points)
            if (p.errors > most) most = p.errors, at = p.bits;
          s += " (in between it goes up to " + rate_text(most, f.grasps) + " at " + std::to_string(at) + " bits)";
        }
        s += ".";
      } else {
        s += "; it falls into that band at " + std::to_string(c.level_from_bits) + " bits";
        const int k = near_exponent(f.family);
        if (k > 0) s += " (" + relative_to_k(c.level_from_bits, k) + ")";
        s += " and stays there.";
      }
      if (f.upper_half_wrong_grasps > c.upper_max_errors)
        s += " " + thousands(f.upper_half_wrong_grasps) + " different grasps are wrong at one precision or more of " +
             "the upper half, against at most " + thousands(c.upper_max_errors) +
             " at any one: which grasps err changes with the precision.";
      break;
    }
  }
  if (c.kind != CurveSummary::Kind::ZeroThroughout) {
    s += " " + thousands(f.binary_input_grasps) + " of its " + thousands(f.grasps) +
         " grasps have only binary input numbers";
    if (f.binary_input_grasps > 0)
      s += " (at most " + std::to_string(f.max_significand_bits) + " significant bits)";
    if (f.binary_input_grasps < f.grasps)
      s += "; the other " + thousands(f.grasps - f.binary_input_grasps) +
           " hold a number with no finite binary expansion (such as k/3, mu = 1/5 or 1120/6351), rounded at every "
           "precision";
    s += ".";
    if (last.errors > 0)
      s += " Errors at " + std::to_string(hi) + " bits: " + thousands(last.errors_exact_inputs) + " of " +
           thousands(last.errors) + " on grasps whose inputs reached the kernel unrounded (the kernel's own " +
           "arithmetic), " + thousands(last.errors - last.errors_exact_inputs) + " on grasps whose inputs were rounded" +
           (last.no_verdict > 0 ? "; " + thousands(last.no_verdict) + " without a verdict (a NaN sign)" : "") + ".";
  }
  return s;
}

void write_exact_degeneracy_text(std::ostream& out, const SweepResult& r) {
  std::vector<std::string> reach, never;
  std::uint64_t errors_hi = 0, errors_hi_exact_inputs = 0;
  int hi = 0;
  for (const SweepFamilyResult& f : r.families) {
    if (!is_exact_degeneracy(f.family) || f.points.empty()) continue;
    const CurveSummary c = summarize_curve(f);
    hi = f.points.back().bits;
    errors_hi += f.points.back().errors;
    errors_hi_exact_inputs += f.points.back().errors_exact_inputs;
    if (c.kind == CurveSummary::Kind::ReachesZero)
      reach.push_back(f.name + " reaches zero at " + std::to_string(c.zero_from_bits) + " bits");
    else if (c.kind == CurveSummary::Kind::ZeroThroughout)
      reach.push_back(f.name + " has no error at any precision");
    else
      never.push_back(f.name);
  }
  if (reach.empty() && never.empty()) return;
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + v[i];
    return s;
  };
  out << "\n**Exact degeneracies.** A grasp of an exactly degenerate family lies on the boundary between the "
         "verdicts (or in the lower-dimensional configuration a kernel must recognise), so the verdict of a "
         "perturbed copy depends on the direction of the perturbation, not on its size. A build at BITS bits sees "
         "every input number rounded to BITS bits: a binary fraction of at most BITS significant bits arrives "
         "unchanged, any other number (k/3, mu = 1/5 or 1120/6351: no finite binary expansion) is perturbed at "
         "every precision, by less as BITS grows but never by nothing. On such grasps more bits need not remove "
         "the error; they change which grasps the rounding pushes to the wrong side.";
  if (r.config.kernel == "ns")
    out << " Kernel ns, the paper's implementation, also divides (dual points (fx/tau, fy/tau)): a quotient is "
           "rounded unless it is a binary fraction short enough for BITS, so a grasp whose inputs arrive exactly "
           "can still lose its degeneracy inside the kernel, at any precision.";
  out << "\n\nIn this run: ";
  if (!never.empty()) out << list(never) << (never.size() == 1 ? " does" : " do") << " not reach zero by " << hi << " bits";
  if (!never.empty() && !reach.empty()) out << "; ";
  if (!reach.empty()) out << list(reach);
  out << ".";
  if (errors_hi > 0)
    out << " Their errors at " << hi << " bits: " << thousands(errors_hi_exact_inputs) << " of "
        << thousands(errors_hi) << " on grasps whose inputs reached the kernel unrounded (the kernel's own "
        << "arithmetic), " << thousands(errors_hi - errors_hi_exact_inputs) << " on grasps with rounded inputs.";
  out << "\n";
}

void write_near_text(std::ostream& out, const SweepResult& r) {
  std::vector<std::string> facts;
  bool stuck = false;
  for (const SweepFamilyResult& f : r.families) {
    const int k = near_exponent(f.family);
    if (k == 0 || f.points.empty()) continue;
    const CurveSummary c = summarize_curve(f);
    const int hi = f.points.back().bits;
    if (c.kind == CurveSummary::Kind::ReachesZero) {
      facts.push_back(f.name + " reaches zero at " + std::to_string(c.zero_from_bits) + " bits");
    } else if (c.kind == CurveSummary::Kind::ZeroThroughout) {
      facts.push_back(f.name + " has no error from " + std::to_string(f.points.front().bits) + " bits on");
    } else {
      std::string fact = f.name + " still errs at " + std::to_string(hi) + " bits (" +
                         rate_text(f.points.back().errors, f.grasps) + ")";
      if (f.points.front().errors > c.upper_max_errors)
        fact += ", after falling to its upper-half level at " + std::to_string(c.level_from_bits) + " bits (" +
                relative_to_k(c.level_from_bits, k) + ")";
      facts.push_back(fact);
      stuck = stuck || hi > k + 16;
    }
  }
  if (facts.empty()) return;
  out << "\n**Degeneracies of a fixed size.** A near:K grasp lies exactly 2^-K (relative, in one input number) off "
         "an exact degeneracy: once the rounding errors, about 2^-BITS relative and grown by the kernel's "
         "arithmetic, stay below that distance, the verdict is the exact one. In this run: ";
  for (std::size_t i = 0; i < facts.size(); ++i) out << (i ? "; " : "") << facts[i];
  out << ".";
  if (stuck)
    out << " A near grasp moves one number only: a base grasp that is degenerate in a second way the move does not "
           "touch (two contacts at one point when the move changes a normal, say) stays exactly degenerate, and such "
           "grasps behave like an exact degeneracy.";
  out << "\n";
}

// Colours of the lines (Paul Tol's bright and muted schemes, distinguishable
// in print and by most colour-blind readers); dashes after the first ten.
const char* const kLineColours[] = {"#4477aa", "#ee6677", "#228833", "#ccbb44", "#66ccee",
                                    "#aa3377", "#332288", "#117733", "#882255", "#999933"};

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

int upper_half_from(const std::vector<int>& bits) {
  if (bits.empty()) return 0;
  const int threshold = bits.front() + (bits.back() - bits.front() + 1) / 2;
  for (int b : bits)
    if (b >= threshold) return b;
  return bits.back();
}

CurveSummary summarize_curve(const SweepFamilyResult& f) {
  CurveSummary c;
  if (f.points.empty()) return c;
  const std::size_t m = f.points.size();
  bool all_equal = true, all_zero = true;
  for (std::size_t k = 0; k < m; ++k) {
    all_equal = all_equal && f.points[k].errors == f.points[0].errors;
    all_zero = all_zero && f.points[k].errors == 0;
    if (k > 0 && f.points[k].errors > f.points[k - 1].errors) ++c.rises;
  }
  std::vector<int> bits;
  for (const SweepPoint& p : f.points) bits.push_back(p.bits);
  c.upper_from_bits = upper_half_from(bits);
  bool first_upper = true;
  for (const SweepPoint& p : f.points) {
    if (p.bits < c.upper_from_bits) continue;
    if (first_upper) c.upper_min_errors = c.upper_max_errors = p.errors;
    first_upper = false;
    c.upper_min_errors = std::min(c.upper_min_errors, p.errors);
    c.upper_max_errors = std::max(c.upper_max_errors, p.errors);
  }
  std::size_t level = m;
  while (level > 0 && f.points[level - 1].errors <= c.upper_max_errors) --level;
  c.level_from_bits = f.points[level].bits;
  if (all_zero) {
    c.kind = CurveSummary::Kind::ZeroThroughout;
  } else if (all_equal) {
    c.kind = CurveSummary::Kind::Flat;
  } else if (f.points.back().errors == 0) {
    c.kind = CurveSummary::Kind::ReachesZero;
    std::size_t k = m - 1;
    while (k > 0 && f.points[k - 1].errors == 0) --k;
    c.zero_from_bits = f.points[k].bits;
  } else {
    c.kind = CurveSummary::Kind::NeverZero;
  }
  return c;
}

std::string curve_kind_name(CurveSummary::Kind k) {
  switch (k) {
    case CurveSummary::Kind::ZeroThroughout: return "zero-throughout";
    case CurveSummary::Kind::Flat: return "flat";
    case CurveSummary::Kind::ReachesZero: return "reaches-zero";
    case CurveSummary::Kind::NeverZero: return "never-zero";
  }
  return "?";
}

void write_sweep_markdown(std::ostream& out, const SweepResult& r) {
  const std::uint64_t grasps = r.config.n * r.families.size();
  out << "# Precision sweep: " << r.config.kernel << " under mpfr:BITS against the exact verdict\n\n";
  out << "Kernel `" << r.config.kernel
      << "` with every input number rounded to nearest at BITS bits and every operation rounded to BITS bits "
         "(MPFR); the reference is `hull-exact`, the exact convex hull of the rational grasp. "
      << thousands(r.config.n) << " grasps a family (indices 0.." << (r.config.n - 1) << " of the corpus, seed "
      << r.config.seed << "), bits " << range_text(r) << " (" << r.bits.size() << " precisions): " << thousands(grasps)
      << " grasps, " << thousands(grasps * r.bits.size()) << " classifications in " << fixed(r.wall_seconds, 1)
      << " s on " << r.threads << (r.threads == 1 ? " thread" : " threads") << ".\n\n";

  out << "## Families\n\n";
  out << "| family | grasps | exact force closure | binary-input grasps (max bits) | errors at "
      << (r.bits.empty() ? 0 : r.bits.front()) << " bits | errors at " << (r.bits.empty() ? 0 : r.bits.back())
      << " bits | curve | time (s) |\n";
  out << "|:---|---:|---:|---:|---:|---:|:---|---:|\n";
  for (const SweepFamilyResult& f : r.families) {
    if (f.points.empty()) continue;
    out << "| " << f.name << " | " << thousands(f.grasps) << " | " << thousands(f.exact_force_closure) << " | "
        << thousands(f.binary_input_grasps);
    if (f.binary_input_grasps > 0) out << " (" << f.max_significand_bits << ")";
    out << " | " << rate_text(f.points.front().errors, f.grasps) << " | " << rate_text(f.points.back().errors, f.grasps)
        << " | " << curve_label(f) << " | " << fixed(f.wall_seconds, 2) << " |\n";
  }

  out << "\n## Error rate by precision\n\n";
  out << "A cell is error rate (errors), 0 for none; errors = false force closure + missed force closure"
         " (+ no verdict), against the exact verdict of the same rational grasp.\n\n";
  out << "| bits |";
  for (const SweepFamilyResult& f : r.families) out << ' ' << f.name << " |";
  out << "\n|---:|";
  for (std::size_t i = 0; i < r.families.size(); ++i) out << "---:|";
  out << '\n';
  for (std::size_t k = 0; k < r.bits.size(); ++k) {
    out << "| " << r.bits[k] << " |";
    for (const SweepFamilyResult& f : r.families)
      out << ' ' << (k < f.points.size() ? rate_text(f.points[k].errors, f.grasps) : "") << " |";
    out << '\n';
  }

  out << "\n## What the curves show\n\n";
  for (const SweepFamilyResult& f : r.families)
    if (!f.points.empty()) out << family_sentence(f) << '\n';
  write_near_text(out, r);
  write_exact_degeneracy_text(out, r);
}

void write_sweep_csv(std::ostream& out, const SweepResult& r) {
  out << "kernel,family,bits,grasps,exact_force_closure,errors,error_rate,false_force_closure,"
         "missed_force_closure,no_verdict,exact_inputs,errors_exact_inputs,kernel_us_per_grasp\n";
  for (const SweepFamilyResult& f : r.families)
    for (const SweepPoint& p : f.points)
      out << csv_field(r.config.kernel) << ',' << csv_field(f.name) << ',' << p.bits << ',' << p.grasps << ','
          << f.exact_force_closure << ',' << p.errors << ',' << json_number(p.error_rate()) << ','
          << p.false_force_closure << ',' << p.missed_force_closure << ',' << p.no_verdict << ',' << p.exact_inputs
          << ',' << p.errors_exact_inputs << ','
          << fixed(p.grasps ? p.kernel_seconds / static_cast<double>(p.grasps) * 1e6 : 0, 3) << '\n';
}

void write_sweep_json(std::ostream& out, const SweepResult& r) {
  out << "{\n  \"sweep\": {\"kernel\": " << json_string(r.config.kernel) << ", \"reference\": \"hull-exact\""
      << ", \"bits_lo\": " << r.config.bits_lo << ", \"bits_hi\": " << r.config.bits_hi
      << ", \"bits_step\": " << r.config.bits_step << ", \"n\": " << r.config.n << ", \"seed\": " << r.config.seed
      << ", \"threads\": " << r.threads << ", \"wall_seconds\": " << json_number(r.wall_seconds) << ", \"bits\": [";
  for (std::size_t k = 0; k < r.bits.size(); ++k) out << (k ? ", " : "") << r.bits[k];
  out << "]},\n  \"families\": [\n";
  for (std::size_t i = 0; i < r.families.size(); ++i) {
    const SweepFamilyResult& f = r.families[i];
    const CurveSummary c = summarize_curve(f);
    out << "    {\"family\": " << json_string(f.name) << ", \"description\": "
        << json_string(family_description(f.family)) << ", \"grasps\": " << f.grasps
        << ", \"exact_force_closure\": " << f.exact_force_closure
        << ", \"binary_input_grasps\": " << f.binary_input_grasps
        << ", \"max_significand_bits\": " << f.max_significand_bits
        << ", \"exact_seconds\": " << json_number(f.exact_seconds)
        << ", \"wall_seconds\": " << json_number(f.wall_seconds) << ",\n     \"curve\": {\"kind\": "
        << json_string(curve_kind_name(c.kind)) << ", \"zero_from_bits\": "
        << (c.kind == CurveSummary::Kind::ReachesZero ? std::to_string(c.zero_from_bits) : "null")
        << ", \"rises\": " << c.rises << ", \"upper_from_bits\": " << c.upper_from_bits
        << ", \"upper_min_errors\": " << c.upper_min_errors << ", \"upper_max_errors\": " << c.upper_max_errors
        << ", \"level_from_bits\": " << c.level_from_bits
        << ", \"upper_half_wrong_grasps\": " << f.upper_half_wrong_grasps << "},\n     \"points\": [\n";
    for (std::size_t k = 0; k < f.points.size(); ++k) {
      const SweepPoint& p = f.points[k];
      out << "      {\"bits\": " << p.bits << ", \"grasps\": " << p.grasps << ", \"errors\": " << p.errors
          << ", \"error_rate\": " << json_number(p.error_rate()) << ", \"false_force_closure\": "
          << p.false_force_closure << ", \"missed_force_closure\": " << p.missed_force_closure
          << ", \"no_verdict\": " << p.no_verdict << ", \"exact_inputs\": " << p.exact_inputs
          << ", \"errors_exact_inputs\": " << p.errors_exact_inputs
          << ", \"kernel_seconds\": " << json_number(p.kernel_seconds) << ", \"wrong_examples\": [";
      for (std::size_t e = 0; e < p.wrong_examples.size(); ++e) out << (e ? ", " : "") << p.wrong_examples[e];
      out << "]}" << (k + 1 < f.points.size() ? "," : "") << '\n';
    }
    out << "     ]}" << (i + 1 < r.families.size() ? "," : "") << '\n';
  }
  out << "  ]\n}\n";
}

Svg sweep_figure(const SweepResult& r) {
  const double left = 80, top = 64, plot_w = 560, plot_h = 340, legend_w = 270;
  const double zero_gap = 26;  // the row for zero errors sits this far below the log part
  const double zero_row = top + plot_h + zero_gap;
  const double x_axis_row = zero_row + 16;
  const double legend_bottom = top + 32.0 * static_cast<double>(r.families.size()) + 20;
  Svg svg(left + plot_w + 30 + legend_w, std::max(x_axis_row + 60, legend_bottom));

  SvgTextStyle title;
  title.size = 15;
  title.anchor = "middle";
  title.bold = true;
  svg.text((left + plot_w) / 2 + 20, 24,
           r.config.kernel + " under mpfr:BITS: error rate against the exact verdict", title);
  SvgTextStyle sub;
  sub.size = 11;
  sub.anchor = "middle";
  svg.text((left + plot_w) / 2 + 20, 42,
           thousands(r.config.n) + " grasps a family, seed " + std::to_string(r.config.seed) +
               "; log scale, no errors on the row marked 0",
           sub);

  // Percent: the least nonzero rate, a decade below, up to the largest.
  double min_pct = 100, max_pct = 0;
  for (const SweepFamilyResult& f : r.families)
    for (const SweepPoint& p : f.points)
      if (p.errors > 0) {
        min_pct = std::min(min_pct, 100 * p.error_rate());
        max_pct = std::max(max_pct, 100 * p.error_rate());
      }
  if (max_pct == 0) min_pct = max_pct = 1;
  Axis y;
  y.log = true;
  y.hi = std::min(100.0, std::pow(10.0, std::ceil(std::log10(max_pct) - 1e-12)));
  y.lo = std::min(std::pow(10.0, std::floor(std::log10(min_pct) + 1e-12)), y.hi / 10);
  y.px_lo = top + plot_h;
  y.px_hi = top;
  Axis x;
  x.lo = r.bits.empty() ? 0 : r.bits.front();
  x.hi = r.bits.empty() ? 1 : r.bits.back();
  x.px_lo = left;
  x.px_hi = left + plot_w;

  draw_y_axis(svg, y, left, left + plot_w, "error rate (%)");
  // The zero row, below a break in the log axis.
  SvgStyle grid;
  grid.stroke = "#dddddd";
  svg.line(left, zero_row, left + plot_w, zero_row, grid);
  svg.line(left - 4, zero_row, left, zero_row);
  SvgStyle brk;
  brk.dash = "3 3";
  brk.stroke = "#888888";
  svg.line(left, top + plot_h, left, x_axis_row, brk);
  SvgTextStyle zl;
  zl.size = 10;
  zl.anchor = "end";
  svg.text(left - 6, zero_row + 3.5, "0", zl);
  draw_x_axis(svg, x, x_axis_row, "bits of precision (mpfr:BITS)");

  const bool markers = r.bits.size() <= 24;
  const double lx = left + plot_w + 30;
  SvgTextStyle legend;
  legend.size = 11;
  svg.text(lx, top - 4, "family, and what its curve does", legend);
  for (std::size_t i = 0; i < r.families.size(); ++i) {
    const SweepFamilyResult& f = r.families[i];
    SvgStyle line;
    line.stroke = kLineColours[i % 10];
    line.stroke_width = 1.8;
    if (i >= 10) line.dash = i % 2 ? "6 3" : "2 2";
    std::vector<SvgPoint> pts;
    for (const SweepPoint& p : f.points) pts.emplace_back(x(p.bits), p.errors > 0 ? y(100 * p.error_rate()) : zero_row);
    svg.comment("family " + f.name);
    svg.polyline(pts, line);
    if (markers) {
      SvgStyle dot;
      dot.stroke = "none";
      dot.fill = line.stroke;
      for (const SvgPoint& p : pts) svg.circle(p.first, p.second, 2.5, dot);
    }
    // Two lines an entry: the family, then what its curve does.
    const double ly = top + 16 + 32.0 * static_cast<double>(i);
    svg.line(lx, ly - 4, lx + 26, ly - 4, line);
    SvgTextStyle name = legend;
    name.bold = true;
    svg.text(lx + 32, ly, f.name, name);
    SvgTextStyle what = legend;
    what.size = 10;
    what.fill = "#444444";
    svg.text(lx + 32, ly + 13, curve_label(f), what);
  }
  return svg;
}

std::vector<std::string> write_sweep_outputs(const SweepResult& r, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const std::function<void(std::ostream&)>& writer) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream out(path, std::ios::binary);
    writer(out);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path);
    written.push_back(path);
  };
  write("sweep.md", [&](std::ostream& o) { write_sweep_markdown(o, r); });
  write("sweep.csv", [&](std::ostream& o) { write_sweep_csv(o, r); });
  write("sweep.json", [&](std::ostream& o) { write_sweep_json(o, r); });
  write("sweep.svg", [&](std::ostream& o) { o << sweep_figure(r).str(); });
  return written;
}

}  // namespace fc
