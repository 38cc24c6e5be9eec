#include "reports/study_output.hpp"

#include <ostream>
#include <sstream>

#include "reports/figures.hpp"
#include "support/json_text.hpp"
#include "support/output_dir.hpp"
#include "support/csv.hpp"
#include "support/text_formats.hpp"
#include "support/triples.hpp"

namespace fc {

void write_csv(std::ostream& out, const StudyResult& r) {
  out << "object,mu,n,seed,triples,exact_force_closure,cache_hit,kernel,time_s,pct_of_ns,force_closure,errors,"
         "errors_input_rounding,errors_arithmetic,false_force_closure,missed_force_closure\n";
  for (const CaseResult& c : r.cases)
    for (const KernelCaseResult& k : c.kernels)
      out << csv_field(c.object) << ',' << c.mu_text() << ',' << c.n << ',' << c.seed << ',' << c.triples << ','
          << c.exact_force_closure << ',' << (c.cache_hit ? 1 : 0) << ',' << csv_field(k.kernel) << ','
          << csv_number(k.time_s) << ',' << csv_number(pct_of_ns(c, k)) << ',' << k.force_closure << ','
          << k.errors << ',' << k.errors_input_rounding << ',' << k.errors_arithmetic << ','
          << k.false_force_closure << ',' << k.missed_force_closure << '\n';
}

void write_json(std::ostream& out, const StudyResult& r) {
  Json mus = Json::array();
  for (const mpq_class& mu : r.mus()) mus.push_back(mu.get_str());
  const StudyCounters& k = r.counters;
  Json study = {{"n", r.n},
                {"seed", r.seed},
                {"threads", r.threads},
                {"parallel", "openmp"},
                {"wall_s", r.wall_s},
                {"kernels", r.kernel_names},
                {"mus", std::move(mus)},
                {"objects", r.objects()},
                {"counters",
                 {{"exact_evaluations", k.exact_evaluations},
                  {"rounded_evaluations", k.rounded_evaluations},
                  {"cache_hits", k.cache_hits},
                  {"cache_misses", k.cache_misses},
                  {"cache_rebuilds", k.cache_rebuilds},
                  {"cache_writes", k.cache_writes}}}};
  Json cases = Json::array(), records = Json::array();
  for (const CaseResult& c : r.cases) {
    cases.push_back({{"object", c.object},
                     {"mu", c.mu_text()},
                     {"n", c.n},
                     {"seed", c.seed},
                     {"triples", c.triples},
                     {"exact_force_closure", c.exact_force_closure},
                     {"cache_hit", c.cache_hit},
                     {"exact_time_s", c.exact_time_s}});
    for (const KernelCaseResult& kr : c.kernels) {
      Json wrong = Json::array();  // each as its contact triple [i, j, k]
      for (std::uint64_t w : kr.wrong_examples) {
        const auto t = triple_at(static_cast<std::size_t>(c.n), w);
        wrong.push_back({t[0], t[1], t[2]});
      }
      records.push_back({{"object", c.object},
                         {"mu", c.mu_text()},
                         {"kernel", kr.kernel},
                         {"triples", c.triples},
                         {"exact_force_closure", c.exact_force_closure},
                         {"time_s", kr.time_s},
                         {"pct_of_ns", pct_of_ns(c, kr)},
                         {"force_closure", kr.force_closure},
                         {"errors", kr.errors},
                         {"errors_input_rounding", kr.errors_input_rounding},
                         {"errors_arithmetic", kr.errors_arithmetic},
                         {"false_force_closure", kr.false_force_closure},
                         {"missed_force_closure", kr.missed_force_closure},
                         {"wrong_examples", std::move(wrong)}});
    }
  }
  out << json_text({{"study", std::move(study)}, {"cases", std::move(cases)}, {"records", std::move(records)}});
}

OutputFiles write_study_outputs(const StudyResult& r, const std::string& dir, bool figures) {
  OutputDir out(dir);
  std::ostringstream tables, comparison, csv, json;
  write_markdown_tables(tables, r);
  write_paper_comparison(comparison, r);
  write_csv(csv, r);
  write_json(json, r);
  out.write("tables.md", tables.str());
  out.write("comparison.md", comparison.str());
  out.write("results.csv", csv.str());
  out.write("results.json", json.str());
  OutputFiles files{out.written()};
  if (figures) {
    const std::vector<std::string> svgs = write_figures(r, out.path("figures"));
    files.written.insert(files.written.end(), svgs.begin(), svgs.end());
  }
  return files;
}

}  // namespace fc
