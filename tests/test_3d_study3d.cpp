// The 3D study's runners on small stand-in contact sets: Table VI's counts
// against hull-exact on every triple (independent of the reduction and the
// pruning), its funnel, and the pruned = unpruned invariant; Table V's exact
// verdicts against hull-exact, its error split, the cache round trip and the
// writers' files.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "kernels/3d/hull_exact3d.hpp"
#include "reports/3d/object3.hpp"
#include "reports/3d/study3d.hpp"
#include "reports/3d/study3d_output.hpp"
#include "reports/3d/table5.hpp"
#include "reports/3d/table6.hpp"
#include "support/triples.hpp"
#include "test_support.hpp"

namespace {

const mpq_class kMu(1, 1);  // wide cones: many force-closure triples on small sets

std::uint64_t hull_exact_count(const std::vector<fc::Contact3>& c, std::uint64_t& undecided) {
  std::uint64_t fc = 0;
  fc::for_each_triple(c.size(), [&](std::size_t i, std::size_t j, std::size_t k) {
    fc::Grasp3 g;
    g.contacts = {c[i], c[j], c[k]};
    const fc::Verdict v = fc::hull_exact3d(g);
    fc += v == fc::Verdict::ForceClosure;
    undecided += v == fc::Verdict::Undecided;
  });
  return fc;
}

}  // namespace

TEST_CASE("table VI: counts against hull-exact, the funnel, pruned = unpruned", "[3d][study3d]") {
  const std::uint64_t seed = fc::test::seed(3);
  INFO("seed " << seed);
  const mpq_class paper_mu(1120, 6351);
  std::uint64_t pruned_pairs = 0;
  for (const fc::Object3Input& o : fc::study_objects3({"octasphere", "box", "octahedron"}, 16, seed))
   for (const mpq_class& mu : {kMu, paper_mu}) {
    INFO(o.name << " mu " << mu.get_str());
    const fc::Table6Row row = fc::run_table6(o, mu);
    pruned_pairs += row.pairs - row.pruned_filtered.kept_pairs;
    std::uint64_t undecided = 0;
    const std::uint64_t reference = hull_exact_count(fc::circular_contacts(o, mu), undecided);
    CHECK(undecided == 0);
    CHECK(row.triples == fc::choose3(16));
    CHECK(row.pairs == fc::choose2(16));
    CHECK(row.unpruned_filtered.force_closure == reference);
    CHECK(row.pruned_filtered.force_closure == reference);
    if (mu == kMu) CHECK(reference > 0);
    const fc::PrunedRun& p = row.pruned_filtered;
    CHECK(p.kept_pairs <= row.pairs);
    CHECK(p.candidate_triples <= row.triples);
    CHECK(p.tested_triples <= p.candidate_triples);
    CHECK(p.force_closure <= p.tested_triples);
    std::printf("table VI %s: %llu/%llu pairs kept, %llu candidates, %llu tested, %llu FC\n", o.name.c_str(),
                static_cast<unsigned long long>(p.kept_pairs), static_cast<unsigned long long>(row.pairs),
                static_cast<unsigned long long>(p.candidate_triples), static_cast<unsigned long long>(p.tested_triples),
                static_cast<unsigned long long>(p.force_closure));
  }
  CHECK(pruned_pairs > 0);
}

TEST_CASE("table V: exact verdicts checked, errors split, cache, files", "[3d][study3d]") {
  const std::uint64_t seed = fc::test::seed(3);
  INFO("seed " << seed);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("fc_study3d_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  fc::Study3Options s;
  s.objects = {"octasphere"};
  s.contacts = 20;
  s.seed = seed;
  s.mu = kMu;
  s.t5.triples = 600;
  s.t5.crosscheck = 600;  // every triple: the count below is then checked in full
  s.t5.slow_subsample = 100;
  s.t5.qhull_subsample = 20;
  s.t5.cache_dir = (dir / "cache").string();
  const fc::Study3Result r = fc::run_study3d(s);
  REQUIRE(r.table5.size() == 1);
  const fc::Table5Row& row = r.table5[0];
  CHECK(row.reference_contradictions == 0);
  CHECK(row.reference_undecided == 0);
  CHECK_FALSE(row.cache_hit);
  // The truth, recounted by hull-exact on the same triples.
  const auto contacts = fc::circular_contacts(r.objects[0], kMu);
  std::uint64_t fc_count = 0;
  for (const fc::Triple3& t : fc::random_triples(contacts.size(), 600, seed)) {
    fc::Grasp3 g;
    g.contacts = {contacts[t[0]], contacts[t[1]], contacts[t[2]]};
    fc_count += fc::hull_exact3d(g) == fc::Verdict::ForceClosure;
  }
  CHECK(row.exact_force_closure == fc_count);
  REQUIRE(row.methods.size() == 7);
  CHECK(row.methods.back().name == "ns");
  CHECK(row.methods.back().precision == "filtered");
  CHECK(row.methods.back().errors == 0);
  for (const fc::Method5& m : row.methods) {
    INFO(m.name << " " << m.precision);
    CHECK(m.errors == m.errors_given + m.errors_arithmetic);
    CHECK(m.errors == m.false_force_closure + m.missed_force_closure);
    CHECK(m.run_on <= row.triples);
  }
  const fc::Study3Result again = fc::run_study3d(s);
  CHECK(again.table5[0].cache_hit);

  const auto files = fc::write_study3d_outputs(r, (dir / "out").string(), true);
  for (const char* f : {"tables3d.md", "comparison3d.md", "table5.csv", "table6.csv", "study3d.json",
                        "figures/objects3d.svg", "figures/time_ratios3d.svg", "figures/pruning_funnel3d.svg"})
    CHECK(std::filesystem::exists(dir / "out" / f));
  std::ostringstream csv;
  fc::write_table5_csv(csv, r);
  CHECK(csv.str().rfind("object,contacts,triples,method,precision,", 0) == 0);
  std::filesystem::remove_all(dir);
}
