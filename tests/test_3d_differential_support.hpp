// The differential run behind tests/test_3d_differential_*.cpp: seeded grasps
// of one 3D corpus family in one cone form, each decided by the exact
// reference hull_exact3d (R^6, no reduction) and by every build of the
// reduced kernels ns and ns-hom. What is asserted, per grasp:
//   - Exact ns == hull_exact3d wherever the reference decides (its
//     Undecided, the `?`, is counted, never compared);
//   - both against the construction's verdict, where the family fixes one;
//   - Filtered == Exact (ns and ns-hom), ns-hom Exact == ns Exact;
//   - Interval never contradicts Exact (Undecided allowed).
// Double is only counted: on degenerate input rounding may legitimately err.
// Every failing grasp is printed as a `.grasps3` line, so it can be replayed
// and minimised from the log alone.
#pragma once

#include <catch2/catch.hpp>

#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "corpus/3d/degenerate_corpus3.hpp"
#include "corpus/3d/grasps3_io.hpp"
#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/ns3.hpp"

namespace fc::test3 {

struct DifferentialTally {
  std::uint64_t grasps = 0;
  std::uint64_t force_closure = 0;   // by exact ns
  std::uint64_t undecided = 0;       // the reference's `?`
  std::uint64_t double_errors = 0;   // ns or ns-hom in double differs from exact ns
  std::uint64_t interval_undecided = 0;
  FilterStats filtered;  // both kernels
  // Broken properties (each must stay zero), and the first failing lines.
  std::uint64_t reference_mismatch = 0;
  std::uint64_t construction_mismatch = 0;
  std::uint64_t build_mismatch = 0;  // filtered, ns-hom exact or interval
  std::vector<std::string> failures;
};

inline std::string grasp3_line(const Grasp3& g) {
  std::ostringstream out;
  try {
    write_grasp3_line(out, g);
  } catch (const std::exception& e) {
    return std::string("(no .grasps3 line: ") + e.what() + ")\n";
  }
  return out.str();
}

inline const char* verdict_name(Verdict v) {
  return v == Verdict::ForceClosure ? "1" : v == Verdict::NotForceClosure ? "0" : "?";
}

// Grasps [0, count) of `spec` for `seed`.
inline DifferentialTally run_differential(const FamilySpec3& spec, std::uint64_t seed, std::uint64_t count) {
  DifferentialTally t;
  auto fail = [&](std::uint64_t& counter, std::uint64_t index, const std::string& what, const Grasp3& g) {
    ++counter;
    if (t.failures.size() < 5)
      t.failures.push_back(spec.name() + " index " + std::to_string(index) + ": " + what + "\n  " + grasp3_line(g));
  };
  for (std::uint64_t i = 0; i < count; ++i) {
    const FamilyGrasp3 fg = make_corpus_grasp3(spec, seed, i);
    const Grasp3& g = fg.grasp;
    ++t.grasps;
    Verdict ref, ns, hom;
    try {
      ref = hull_exact3d(g);
      ns = evaluate3<precision::Exact>(Ns3Kernel(), g);
      hom = evaluate3<precision::Exact>(Ns3HomogeneousKernel(), g);
    } catch (...) {
      std::cerr << "3d differential: exception on " << spec.name() << " index " << i << ":\n  " << grasp3_line(g);
      throw;
    }
    t.force_closure += ns == Verdict::ForceClosure;
    if (ns == Verdict::Undecided) fail(t.build_mismatch, i, "exact ns undecided", g);
    if (ref == Verdict::Undecided) {
      ++t.undecided;
    } else if (ref != ns) {
      fail(t.reference_mismatch, i,
           std::string("hull_exact3d ") + verdict_name(ref) + ", exact ns " + verdict_name(ns), g);
    }
    if (fg.known_verdict) {
      const Verdict want = verdict(*fg.known_verdict);
      if (ns != want || (ref != want && ref != Verdict::Undecided))
        fail(t.construction_mismatch, i,
             std::string("construction ") + verdict_name(want) + ", exact ns " + verdict_name(ns) +
                 ", hull_exact3d " + verdict_name(ref),
             g);
    }
    if (hom != ns) fail(t.build_mismatch, i, std::string("exact ns-hom ") + verdict_name(hom), g);
    const Verdict fns = evaluate3<precision::Filtered>(Ns3Kernel(), g, &t.filtered);
    const Verdict fhom = evaluate3<precision::Filtered>(Ns3HomogeneousKernel(), g, &t.filtered);
    if (fns != ns) fail(t.build_mismatch, i, std::string("filtered ns ") + verdict_name(fns), g);
    if (fhom != ns) fail(t.build_mismatch, i, std::string("filtered ns-hom ") + verdict_name(fhom), g);
    for (Verdict iv : {evaluate3<precision::Interval>(Ns3Kernel(), g),
                       evaluate3<precision::Interval>(Ns3HomogeneousKernel(), g)}) {
      if (iv == Verdict::Undecided) ++t.interval_undecided;
      else if (iv != ns) fail(t.build_mismatch, i, std::string("interval ") + verdict_name(iv), g);
    }
    const Verdict dns = evaluate3<precision::Double>(Ns3Kernel(), g);
    const Verdict dhom = evaluate3<precision::Double>(Ns3HomogeneousKernel(), g);
    t.double_errors += dns != ns || dhom != ns;
  }
  return t;
}

// Runs `count` grasps of `family` in `form`, prints the tally, asserts the
// properties above and that the reference left at most `max_undecided` of
// them undecided (a fraction; the callers say why a family may need more).
inline void check_differential(const std::string& family, std::uint64_t seed, std::uint64_t count,
                               double max_undecided) {
  std::string why;
  const std::optional<FamilySpec3> spec = parse_family3(family, &why);
  REQUIRE(spec.has_value());
  const DifferentialTally t = run_differential(*spec, seed, count);
  std::ostringstream line;
  line << "3d differential " << family << " seed " << seed << ": " << t.grasps << " grasps, "
       << t.force_closure << " FC, " << t.undecided << " undecided by hull_exact3d, " << t.double_errors
       << " double errors, " << t.interval_undecided << " interval undecided, " << t.filtered.fallbacks
       << " of " << t.filtered.evaluations << " filtered fall back to exact";
  std::cout << line.str() << '\n';
  INFO(line.str());
  if (t.double_errors > 0) WARN(family << ": double differs from exact on " << t.double_errors << " grasps");
  for (const std::string& f : t.failures) UNSCOPED_INFO(f);
  CHECK(t.grasps == count);
  CHECK(t.reference_mismatch == 0);
  CHECK(t.construction_mismatch == 0);
  CHECK(t.build_mismatch == 0);
  CHECK(static_cast<double>(t.undecided) <= max_undecided * static_cast<double>(t.grasps));
}

}  // namespace fc::test3
