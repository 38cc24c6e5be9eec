// The 3D study's data files (CSV, JSON) and the one call that writes every
// output of a run into a directory.
#include <ostream>
#include <sstream>

#include "reports/3d/figures3d.hpp"
#include "reports/3d/study3d_output.hpp"
#include "support/csv.hpp"
#include "support/json_text.hpp"
#include "support/output_dir.hpp"

namespace fc {

namespace {

std::string u(std::uint64_t v) { return std::to_string(v); }

Json triples_json(const std::vector<Triple3>& ts) {
  Json a = Json::array();
  for (const Triple3& t : ts) a.push_back({t[0], t[1], t[2]});
  return a;
}

}  // namespace

void write_table5_csv(std::ostream& out, const Study3Result& r) {
  write_csv_row(out, {"object", "contacts", "triples", "method", "precision", "run_on", "subsampled", "time_s",
                      "measured_s", "ratio_to_ns_double", "force_closure", "errors", "errors_linearization_or_input",
                      "errors_arithmetic", "false_force_closure", "missed_force_closure"});
  for (const Table5Row& row : r.table5)
    for (const Method5& m : row.methods)
      write_csv_row(out, {row.object, u(row.contacts), u(row.triples), m.name, m.precision, u(m.run_on),
                          m.subsampled ? "1" : "0", csv_number(m.time_s), csv_number(m.measured_s),
                          csv_number(ratio_to_ns_double(row, m)), u(m.force_closure), u(m.errors),
                          u(m.errors_given), u(m.errors_arithmetic), u(m.false_force_closure),
                          u(m.missed_force_closure)});
}

void write_table6_csv(std::ostream& out, const Study3Result& r) {
  write_csv_row(out, {"object", "contacts", "pairs", "kept_pairs", "pair_rejection", "candidate_triples",
                      "tested_triples", "force_closure", "pruned_s_double", "pruned_s_filtered", "triples",
                      "unpruned_s_double", "unpruned_s_filtered", "pruned_force_closure_double",
                      "unpruned_force_closure_double", "fallbacks"});
  for (const Table6Row& row : r.table6) {
    const PrunedRun& p = row.pruned_filtered;
    write_csv_row(out, {row.object, u(row.contacts), u(row.pairs), u(p.kept_pairs), csv_number(row.pair_rejection()),
                        u(p.candidate_triples), u(p.tested_triples), u(p.force_closure),
                        csv_number(row.pruned_double.time_s), csv_number(p.time_s), u(row.triples),
                        csv_number(row.unpruned_double.time_s), csv_number(row.unpruned_filtered.time_s),
                        u(row.pruned_double.force_closure), u(row.unpruned_double.force_closure),
                        u(p.fallbacks + row.unpruned_filtered.fallbacks)});
  }
}

void write_study3d_json(std::ostream& out, const Study3Result& r) {
  const Study3Options& o = r.options;
  Json objects = Json::array();
  for (const Object3Input& ob : r.objects)
    objects.push_back({{"name", ob.name}, {"triangles", ob.mesh.triangles.size()}, {"contacts", ob.contacts.size()}});
  Json study = {{"mu", o.mu.get_str()},       {"contacts", o.contacts},   {"seed", o.seed},
                {"table5_triples", o.t5.triples}, {"facets", o.t5.facets}, {"crosscheck", o.t5.crosscheck},
                {"slow_us", o.t5.slow_us},     {"slow_subsample", o.t5.slow_subsample},
                {"qhull_subsample", o.t5.qhull_subsample}, {"threads", r.threads}, {"parallel", "openmp"},
                {"wall_s", r.wall_s},          {"objects", std::move(objects)}};
  Json t5 = Json::array();
  for (const Table5Row& row : r.table5) {
    Json methods = Json::array();
    for (const Method5& m : row.methods)
      methods.push_back({{"method", m.name}, {"precision", m.precision}, {"run_on", m.run_on},
                         {"subsampled", m.subsampled}, {"time_s", m.time_s}, {"measured_s", m.measured_s},
                         {"ratio_to_ns_double", ratio_to_ns_double(row, m)}, {"force_closure", m.force_closure},
                         {"errors", m.errors}, {"errors_linearization_or_input", m.errors_given},
                         {"errors_arithmetic", m.errors_arithmetic}, {"false_force_closure", m.false_force_closure},
                         {"missed_force_closure", m.missed_force_closure}, {"wrong_examples", triples_json(m.wrong)}});
    t5.push_back({{"object", row.object}, {"contacts", row.contacts}, {"triples", row.triples},
                  {"exact_force_closure", row.exact_force_closure}, {"cache_hit", row.cache_hit},
                  {"reference_checked", row.reference_checked}, {"reference_undecided", row.reference_undecided},
                  {"reference_contradictions", row.reference_contradictions},
                  {"contradictions", triples_json(row.contradictions)}, {"methods", std::move(methods)}});
  }
  Json t6 = Json::array();
  for (const Table6Row& row : r.table6) {
    auto pruned = [](const PrunedRun& p) {
      return Json{{"kept_pairs", p.kept_pairs}, {"candidate_triples", p.candidate_triples},
                  {"tested_triples", p.tested_triples}, {"force_closure", p.force_closure},
                  {"fallbacks", p.fallbacks}, {"time_s", p.time_s}};
    };
    auto unpruned = [](const UnprunedRun& p) {
      return Json{{"force_closure", p.force_closure}, {"fallbacks", p.fallbacks}, {"time_s", p.time_s}};
    };
    t6.push_back({{"object", row.object}, {"contacts", row.contacts}, {"pairs", row.pairs}, {"triples", row.triples},
                  {"pair_rejection", row.pair_rejection()}, {"pruned_filtered", pruned(row.pruned_filtered)},
                  {"pruned_double", pruned(row.pruned_double)}, {"unpruned_filtered", unpruned(row.unpruned_filtered)},
                  {"unpruned_double", unpruned(row.unpruned_double)}});
  }
  out << json_text(Json{{"study", std::move(study)}, {"table5", std::move(t5)}, {"table6", std::move(t6)}});
}

std::vector<std::string> write_study3d_outputs(const Study3Result& r, const std::string& dir, bool figures) {
  OutputDir out(dir);
  auto text = [&](const char* name, void (*writer)(std::ostream&, const Study3Result&)) {
    std::ostringstream s;
    writer(s, r);
    out.write(name, s.str());
  };
  text("tables3d.md", write_tables3d);
  text("comparison3d.md", write_comparison3d);
  if (!r.table5.empty()) text("table5.csv", write_table5_csv);
  if (!r.table6.empty()) text("table6.csv", write_table6_csv);
  text("study3d.json", write_study3d_json);
  std::vector<std::string> written = out.written();
  if (figures)
    for (const std::string& f : write_figures3d(r, dir + "/figures")) written.push_back(f);
  return written;
}

}  // namespace fc
