// Writes the seed corpus of verdict_agreement_fuzzer: a few generic grasps
// and the degenerate families of corpus/grasp_families.hpp (collinear,
// repeated contacts, zero torque, concurrent lines, points at infinity),
// non-finite and invalid numbers, scaled and nudged variants, each encoded in
// the byte format of grasp_line_from_bytes.hpp. Every seed is decoded again
// and its line printed, with the exact ns-hom verdict when the reader accepts
// it, so the listing shows what the seeds state.
//
//   write_verdict_seeds DIR      (DIR = corpus/fuzz_seeds/verdict_agreement)
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "corpus/grasps_io.hpp"
#include "fuzz/harnesses/grasp_line_from_bytes.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/ns/ns.hpp"

namespace {

using fc::fuzz::DoubleSpelling;
using fc::fuzz::GraspBytesWriter;
using fc::fuzz::LineKind;
using fc::fuzz::NumberMode;

struct Seed {
  std::string name;
  std::vector<std::uint8_t> bytes;
};

using Small = std::pair<int, int>;  // n/d
Small I(int n) { return {n, 1}; }

std::vector<std::uint8_t> small_line(LineKind kind, const std::vector<Small>& values) {
  GraspBytesWriter w(NumberMode::SmallFractions, kind);
  for (const Small& v : values)
    if (!w.small(v.first, v.second)) std::abort();
  return w.bytes();
}

std::vector<std::uint8_t> scaled_line(LineKind kind, int k, int j, const std::vector<Small>& values) {
  GraspBytesWriter w(NumberMode::ScaledSmall, kind);
  w.scale_exponents(k, j);
  for (const Small& v : values)
    if (!w.small(v.first, v.second)) std::abort();
  return w.bytes();
}

std::vector<std::uint8_t> raw_line(LineKind kind, DoubleSpelling spelling, const std::vector<double>& values,
                                   int mpfr_bits = 53) {
  GraspBytesWriter w(NumberMode::RawDoubles, kind, spelling, mpfr_bits);
  for (double v : values) w.raw(v);
  return w.bytes();
}

// x y nx ny for three contacts, then mu.
const std::vector<Small> kGenericFc = {I(0), I(2), I(0), I(-1), I(-2), I(-1), I(2), I(1), I(2), I(-1), I(-2), I(1), {1, 2}};
const std::vector<Small> kGenericNotFc = {I(0), I(2), I(0), I(-1), I(-2), I(-1), I(0), I(-1), I(2), I(-1), I(0), I(-1), {1, 2}};
// The paper's Fig. 8: contacts on one line with equal normals.
const std::vector<Small> kCollinear = {I(-2), I(0), I(0), I(1), I(0), I(0), I(0), I(1), I(2), I(0), I(0), I(1), {1, 2}};
// Two contacts on the line y = 0 pushing against a third: a two-finger squeeze.
const std::vector<Small> kSqueeze = {I(-1), I(0), I(1), I(0), I(1), I(0), I(-1), I(0), I(0), I(3), I(0), I(-1), {1, 3}};
const std::vector<Small> kRepeated = {I(1), I(1), I(-1), I(-1), I(1), I(1), I(-1), I(-1), I(-1), I(0), I(1), I(0), I(1)};
// p2 - p1 = (1, 1) is parallel to contact 2's cone edge n - mu rot90(n) = (1, 1).
const std::vector<Small> kZeroTorque = {I(0), I(0), I(1), I(0), I(1), I(1), I(0), I(1), I(-2), I(1), I(1), I(-1), I(1)};
// One cone edge per contact with its line of action through the origin: the
// force-closure boundary.
const std::vector<Small> kConcurrentCone = {I(0), I(2), I(0), I(-1), I(1), I(-1),  I(-2), I(-1), I(2), I(1), I(2), I(-1),
                                            I(2), I(-1), I(-2), I(1), I(-1), I(2)};
// Contacts at the coordinate origin: zero-torque wrenches about it.
const std::vector<Small> kAtOrigin = {I(0), I(0), I(0), I(1), I(0), I(0), I(1), I(0), I(3), I(3), I(-1), I(-1), {1, 3}};
const std::vector<Small> kMus = {I(0), I(2), I(0), I(-1), {1, 2}, I(-2), I(-1), I(2), I(1), {1, 4},
                                 I(2), I(-1), I(-2), I(1), I(3)};

std::vector<Seed> seeds() {
  std::vector<Seed> s;
  s.push_back({"small_generic_fc", small_line(LineKind::Plain, kGenericFc)});
  s.push_back({"small_generic_not_fc", small_line(LineKind::Plain, kGenericNotFc)});
  s.push_back({"small_collinear", small_line(LineKind::Plain, kCollinear)});
  s.push_back({"small_squeeze", small_line(LineKind::Plain, kSqueeze)});
  s.push_back({"small_repeated_contact", small_line(LineKind::Plain, kRepeated)});
  s.push_back({"small_zero_torque", small_line(LineKind::Plain, kZeroTorque)});
  s.push_back({"small_concurrent_cone", small_line(LineKind::Cone, kConcurrentCone)});
  s.push_back({"small_at_origin", small_line(LineKind::Plain, kAtOrigin)});
  s.push_back({"small_mus", small_line(LineKind::Mus, kMus)});
  {
    std::vector<Small> zero_normal = kGenericFc;
    zero_normal[2] = zero_normal[3] = I(0);
    s.push_back({"small_zero_normal", small_line(LineKind::Plain, zero_normal)});
    std::vector<Small> zero_mu = kGenericFc;
    zero_mu[12] = I(0);
    s.push_back({"small_zero_mu", small_line(LineKind::Plain, zero_mu)});
    std::vector<Small> negative_mu = kGenericFc;
    negative_mu[12] = {-1, 2};
    s.push_back({"small_negative_mu", small_line(LineKind::Plain, negative_mu)});
    std::vector<Small> opposite_edges = kConcurrentCone;
    opposite_edges[4] = I(0), opposite_edges[5] = I(1);  // l = (0, -1), r = (0, 1)
    s.push_back({"small_cone_opposite_edges", small_line(LineKind::Cone, opposite_edges)});
  }

  // Power-of-two scalings at the ends of double's range and beyond it.
  s.push_back({"scaled_generic_tiny", scaled_line(LineKind::Plain, -1074, 0, kGenericFc)});
  s.push_back({"scaled_generic_huge", scaled_line(LineKind::Plain, 1023, 0, kGenericFc)});
  s.push_back({"scaled_collinear_beyond_double", scaled_line(LineKind::Plain, -1100, 1100, kCollinear)});
  s.push_back({"scaled_zero_torque_directions", scaled_line(LineKind::Plain, 0, -1074, kZeroTorque)});
  s.push_back({"scaled_concurrent_cone", scaled_line(LineKind::Cone, 600, -600, kConcurrentCone)});

  // Raw doubles: a generic grasp in each spelling, then the special values.
  const std::vector<double> generic = {0.1, 1.7, 0.0, -1.0, -1.3, -0.9, 2.0, 1.1, 1.9, -1.2, -2.0, 0.9, 1120.0 / 6351.0};
  s.push_back({"raw_generic_format_rational", raw_line(LineKind::Plain, DoubleSpelling::FormatRational, generic)});
  s.push_back({"raw_generic_printf_hex", raw_line(LineKind::Plain, DoubleSpelling::PrintfHex, generic, 24)});
  s.push_back({"raw_generic_exact_decimal", raw_line(LineKind::Plain, DoubleSpelling::ExactDecimal, generic, 2)});
  s.push_back({"raw_generic_alternating", raw_line(LineKind::Plain, DoubleSpelling::Alternating, generic, 113)});
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double tiny = std::numeric_limits<double>::denorm_min(), huge = std::numeric_limits<double>::max();
  for (auto [name, special] : {std::pair{"nan", nan}, {"inf", inf}, {"minus_inf", -inf}}) {
    std::vector<double> v = generic;
    v[5] = special;
    for (DoubleSpelling sp : {DoubleSpelling::FormatRational, DoubleSpelling::PrintfHex})
      s.push_back({std::string("raw_") + name + (sp == DoubleSpelling::PrintfHex ? "_printf" : "_words"),
                   raw_line(LineKind::Plain, sp, v)});
  }
  {
    std::vector<double> v = generic;
    v[12] = -0.0;
    s.push_back({"raw_mu_minus_zero", raw_line(LineKind::Plain, DoubleSpelling::PrintfHex, v)});
  }
  s.push_back({"raw_subnormal_grasp",
               raw_line(LineKind::Plain, DoubleSpelling::ExactDecimal,
                        {0.0, 2 * tiny, 0.0, -tiny, -2 * tiny, -tiny, 2 * tiny, tiny, 2 * tiny, -tiny, -2 * tiny, tiny, 0.5})});
  s.push_back({"raw_huge_grasp",
               raw_line(LineKind::Plain, DoubleSpelling::PrintfHex,
                        {0.0, huge, 0.0, -1e308, -huge, -huge / 2, 1e308, 1e300, huge, -huge / 2, -1e308, 1e300, 1e308})});
  s.push_back({"raw_mixed_magnitudes",
               raw_line(LineKind::Mus, DoubleSpelling::Alternating,
                        {1e-300, 1e300, 0.0, -1.0, 1e-5, -1e200, -1e-200, 1e10, 1e-10, 1e-320, 1e-300, -1e-300, -1.0, 1e-320, 1e5})});

  // Mixed: near-collinear contacts one ulp apart, powers of two, raw doubles.
  {
    GraspBytesWriter w(NumberMode::Mixed, LineKind::Plain, DoubleSpelling::PrintfHex);
    w.mixed_small(-2, 1), w.mixed_small(0, 1), w.mixed_small(0, 1), w.mixed_small(1, 1);
    w.mixed_small(0, 1), w.mixed_nudged(0, 1, 1), w.mixed_small(0, 1), w.mixed_small(1, 1);
    w.mixed_small(2, 1), w.mixed_nudged(0, 1, -1), w.mixed_small(0, 1), w.mixed_small(1, 1);
    w.mixed_small(1, 2);
    s.push_back({"mixed_nearly_collinear", w.bytes()});
  }
  {
    GraspBytesWriter w(NumberMode::Mixed, LineKind::Plain, DoubleSpelling::Alternating, 11);
    w.mixed_nudged(0, 1, 0), w.mixed_nudged(2, 1, 3), w.mixed_small(0, 1), w.mixed_small(-1, 1);
    w.mixed_nudged(-2, 1, -2), w.mixed_nudged(-1, 1, 1), w.mixed_small(2, 1), w.mixed_nudged(1, 1, 5);
    w.mixed_nudged(2, 1, -7), w.mixed_nudged(-1, 1, 0), w.mixed_small(-2, 1), w.mixed_nudged(1, 1, -5);
    w.mixed_nudged(1, 3, 1);
    s.push_back({"mixed_nudged_generic", w.bytes()});
  }
  {
    GraspBytesWriter w(NumberMode::Mixed, LineKind::Cone, DoubleSpelling::FormatRational, 7);
    w.mixed_power_of_two(false, -1074), w.mixed_power_of_two(false, 1023), w.mixed_small(0, 1), w.mixed_small(-1, 1);
    w.mixed_small(1, 1), w.mixed_small(-1, 1);
    w.mixed_power_of_two(true, 1023), w.mixed_power_of_two(true, -1074), w.mixed_small(2, 1), w.mixed_small(1, 1);
    w.mixed_small(2, 1), w.mixed_small(-1, 1);
    w.mixed_raw(0.75), w.mixed_raw(-1e-310), w.mixed_small(-2, 1), w.mixed_small(1, 1);
    w.mixed_small(-1, 1), w.mixed_small(2, 1);
    s.push_back({"mixed_powers_of_two_cone", w.bytes()});
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_verdict_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  for (const Seed& seed : seeds()) {
    std::ofstream out(dir + "/" + seed.name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(seed.bytes.data()), static_cast<std::streamsize>(seed.bytes.size()));
    if (!out) {
      std::fprintf(stderr, "write_verdict_seeds: cannot write %s/%s\n", dir.c_str(), seed.name.c_str());
      return 1;
    }
    const fc::fuzz::DecodedGraspLine d = fc::fuzz::decode_grasp_line(seed.bytes.data(), seed.bytes.size());
    const std::string line = d.line();
    std::string why;
    const auto g = fc::parse_grasp_line(line, &why);
    std::string shown = line.size() > 160 ? line.substr(0, 160) + "..." : line;
    if (g) {
      const fc::Verdict v = fc::Evaluate<fc::precision::Exact>::run(fc::NsHomogeneousKernel{}, *g);
      std::printf("%-32s %c  %s\n", seed.name.c_str(), fc::verdict_char(v), shown.c_str());
    } else {
      std::printf("%-32s -  %s\n%34s(rejected: %s)\n", seed.name.c_str(), shown.c_str(), "", why.c_str());
    }
  }
  return 0;
}
