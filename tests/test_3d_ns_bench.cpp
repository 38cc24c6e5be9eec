// One-off timing of the reduced NS kernels (hidden: run it by its tag,
// build/tests/fc_tests "[.3d-bench]"). Generic circular grasps: contacts at
// rational points of the sphere of radius 100, inward normals -p,
// mu = 1120/6351. The inputs are converted to each number type before the
// clock starts (as the 2D benchmark streams prepared doubles); filtered runs
// its full policy, exact fallbacks included. It prints figures and asserts
// only that the builds agree.
#include <chrono>
#include <random>

#include "test_3d_ns_random.hpp"
#include "test_3d_ns_support.hpp"
#include "test_support.hpp"

using namespace fc;
using namespace fc::test3;

namespace {

std::vector<Grasp3> sphere_grasps(std::uint64_t seed, int n, const mpq_class& mu) {
  std::mt19937_64 rng(seed);
  std::vector<Grasp3> out(n);
  for (Grasp3& g : out)
    for (Contact3& c : g.contacts) {
      const Vec3Q p = sphere_point(rng, mpq_class(100));
      c = Contact3::circular(p, {-p[0], -p[1], -p[2]}, mu);
    }
  return out;
}

template <class F>
double ns_per(int n, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
}

template <class Kernel>
void time_kernel(const char* name, const Kernel& kernel, const std::vector<Grasp3>& grasps, int exact_n) {
  const int n = static_cast<int>(grasps.size());
  std::vector<Grasp3View<double>> dv;
  std::vector<Grasp3View<SemiStaticDouble>> bv;
  for (const Grasp3& g : grasps) {
    dv.push_back(to_grasp3_view<double>(g));
    bv.push_back(to_grasp3_view<SemiStaticDouble>(g));
  }
  std::vector<Grasp3View<Rational>> qv;
  for (int i = 0; i < exact_n; ++i) qv.push_back(to_grasp3_view<Rational>(grasps[i]));

  int fc_double = 0, fc_filtered = 0, fc_exact = 0;
  std::array<int, 5> cases{};
  for (const auto& g : qv) ++cases[static_cast<int>(reduce3(g).kase)];
  const double t_double = ns_per(n, [&] {
    for (const auto& g : dv) fc_double += kernel(g);
  });
  FilterStats stats;
  const double t_filtered = ns_per(n, [&] {
    for (int i = 0; i < n; ++i)
      fc_filtered += Evaluate3<precision::Filtered>::run_prepared(kernel, bv[i], grasps[i], &stats) ==
                     Verdict::ForceClosure;
  });
  int fc_semi = 0;
  const double t_semi_kernel = ns_per(n, [&] {
    for (const auto& g : bv) fc_semi += kernel(g);
  });
  // The same on a cache-resident 5,000 grasps, 20 rounds: arithmetic
  // rather than memory traffic.
  int hot = 0;
  const double t_hot_double = ns_per(100000, [&] {
    for (int r = 0; r < 20; ++r)
      for (int i = 0; i < 5000; ++i) hot += kernel(dv[i]);
  });
  const double t_hot_semi = ns_per(100000, [&] {
    for (int r = 0; r < 20; ++r)
      for (int i = 0; i < 5000; ++i) hot += kernel(bv[i]);
  });
  const double t_hot_filtered = ns_per(100000, [&] {
    for (int r = 0; r < 20; ++r)
      for (int i = 0; i < 5000; ++i)
        hot += Evaluate3<precision::Filtered>::run_prepared(kernel, bv[i], grasps[i]) == Verdict::ForceClosure;
  });
  WARN(name << ": the semi-static stage alone (no policy wrapper) " << t_semi_kernel
            << " ns/test; cache-resident 5,000 x 20: double " << t_hot_double << ", semi-static stage "
            << t_hot_semi << ", filtered " << t_hot_filtered << " (" << t_hot_filtered / t_hot_double
            << "x double) [" << hot << "]");
  int agree = 0;
  const double t_exact = ns_per(exact_n, [&] {
    for (int i = 0; i < exact_n; ++i) {
      const bool v = kernel(qv[i]);
      fc_exact += v;
      agree += v == kernel(dv[i]);
    }
  });
  // Exact time includes one double call per grasp; negligible beside it.
  WARN(name << ": " << n << " grasps; ns/test double " << t_double << ", filtered " << t_filtered << " ("
            << t_filtered / t_double << "x double, " << stats.fallbacks << " fallbacks), exact " << t_exact
            << " on " << exact_n << "; FC double " << fc_double << ", filtered " << fc_filtered
            << "; exact sample: FC " << fc_exact << ", cases collinear/misses/tangent/touches/planar "
            << cases[0] << "/" << cases[1] << "/" << cases[2] << "/" << cases[3] << "/" << cases[4]
            << "; double agrees with exact on " << agree);
  CHECK(agree == exact_n);
}

}  // namespace

TEST_CASE("3d bench: reduced NS on generic circular grasps", "[.3d-bench]") {
  const std::uint64_t seed = fc::test::seed(1);
  WARN("seed " << seed);
  const auto grasps = sphere_grasps(seed, 100000, mpq_class(1120, 6351));
  time_kernel("ns3", Ns3Kernel(), grasps, 2000);
  time_kernel("ns3-hom", Ns3HomogeneousKernel(), grasps, 2000);
  // Wider cones (mu = 3/2): more grasps reach the planar test.
  const auto wide = sphere_grasps(seed + 1, 100000, mpq_class(3, 2));
  time_kernel("ns3, mu 3/2", Ns3Kernel(), wide, 1000);
}
