// The sweep's Markdown: the tables, and the prose that says, from the
// counts alone, what each family's curve does and what that means for a
// degeneracy of a fixed size (near:K) or of none (an exact degeneracy).
#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include "reports/sweep_curve.hpp"
#include "reports/sweep_labels.hpp"
#include "reports/sweep_writers.hpp"
#include "support/text_formats.hpp"

namespace fc {

namespace {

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

}  // namespace

void write_sweep_markdown(std::ostream& out, const SweepResult& r) {
  const std::uint64_t grasps = r.config.n * r.families.size();
  out << "# Precision sweep: " << r.config.kernel << " under mpfr:BITS against the exact verdict\n\n";
  out << "Kernel `" << r.config.kernel
      << "` with every input number rounded to nearest at BITS bits and every operation rounded to BITS bits "
         "(MPFR); the reference is `hull-exact`, the exact convex hull of the rational grasp. "
      << thousands(r.config.n) << " grasps a family (indices 0.." << (r.config.n - 1) << " of the corpus, seed "
      << r.config.seed << "), bits " << range_text(r) << " (" << r.bits.size() << " precisions): " << thousands(grasps)
      << " grasps, " << thousands(grasps * r.bits.size()) << " classifications in " << fixed_text(r.wall_seconds, 1)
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
        << " | " << curve_label(f) << " | " << fixed_text(f.wall_seconds, 2) << " |\n";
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

}  // namespace fc
