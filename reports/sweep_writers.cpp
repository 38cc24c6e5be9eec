#include "reports/sweep_writers.hpp"

#include <ostream>
#include <sstream>

#include "reports/sweep_curve.hpp"
#include "reports/sweep_labels.hpp"
#include "support/json_text.hpp"
#include "support/output_dir.hpp"
#include "support/csv.hpp"
#include "support/text_formats.hpp"

namespace fc {

void write_sweep_csv(std::ostream& out, const SweepResult& r) {
  out << "kernel,family,bits,grasps,exact_force_closure,errors,error_rate,false_force_closure,"
         "missed_force_closure,no_verdict,exact_inputs,errors_exact_inputs,kernel_us_per_grasp\n";
  for (const SweepFamilyResult& f : r.families)
    for (const SweepPoint& p : f.points)
      out << csv_field(r.config.kernel) << ',' << csv_field(f.name) << ',' << p.bits << ',' << p.grasps << ','
          << f.exact_force_closure << ',' << p.errors << ',' << csv_number(p.error_rate()) << ','
          << p.false_force_closure << ',' << p.missed_force_closure << ',' << p.no_verdict << ',' << p.exact_inputs
          << ',' << p.errors_exact_inputs << ','
          << fixed_text(p.grasps ? p.kernel_seconds / static_cast<double>(p.grasps) * 1e6 : 0, 3) << '\n';
}

void write_sweep_json(std::ostream& out, const SweepResult& r) {
  Json sweep = {{"kernel", r.config.kernel},       {"reference", "hull-exact"},
                {"bits_lo", r.config.bits_lo},     {"bits_hi", r.config.bits_hi},
                {"bits_step", r.config.bits_step}, {"n", r.config.n},
                {"seed", r.config.seed},           {"threads", r.threads},
                {"wall_seconds", r.wall_seconds},  {"bits", r.bits}};
  Json families = Json::array();
  for (const SweepFamilyResult& f : r.families) {
    const CurveSummary c = summarize_curve(f);
    Json curve = {{"kind", curve_kind_name(c.kind)},
                  {"zero_from_bits", c.kind == CurveSummary::Kind::ReachesZero ? Json(c.zero_from_bits) : Json()},
                  {"rises", c.rises},
                  {"upper_from_bits", c.upper_from_bits},
                  {"upper_min_errors", c.upper_min_errors},
                  {"upper_max_errors", c.upper_max_errors},
                  {"level_from_bits", c.level_from_bits},
                  {"upper_half_wrong_grasps", f.upper_half_wrong_grasps}};
    Json points = Json::array();
    for (const SweepPoint& p : f.points)
      points.push_back({{"bits", p.bits},
                        {"grasps", p.grasps},
                        {"errors", p.errors},
                        {"error_rate", p.error_rate()},
                        {"false_force_closure", p.false_force_closure},
                        {"missed_force_closure", p.missed_force_closure},
                        {"no_verdict", p.no_verdict},
                        {"exact_inputs", p.exact_inputs},
                        {"errors_exact_inputs", p.errors_exact_inputs},
                        {"kernel_seconds", p.kernel_seconds},
                        {"wrong_examples", p.wrong_examples}});
    families.push_back({{"family", f.name},
                        {"description", family_description(f.family)},
                        {"grasps", f.grasps},
                        {"exact_force_closure", f.exact_force_closure},
                        {"binary_input_grasps", f.binary_input_grasps},
                        {"max_significand_bits", f.max_significand_bits},
                        {"exact_seconds", f.exact_seconds},
                        {"wall_seconds", f.wall_seconds},
                        {"curve", std::move(curve)},
                        {"points", std::move(points)}});
  }
  out << json_text({{"sweep", std::move(sweep)}, {"families", std::move(families)}});
}

std::vector<std::string> write_sweep_outputs(const SweepResult& r, const std::string& dir) {
  OutputDir out(dir);
  std::ostringstream md, csv, json;
  write_sweep_markdown(md, r);
  write_sweep_csv(csv, r);
  write_sweep_json(json, r);
  out.write("sweep.md", md.str());
  out.write("sweep.csv", csv.str());
  out.write("sweep.json", json.str());
  out.write("sweep.svg", sweep_figure(r).str());
  return out.written();
}

}  // namespace fc
