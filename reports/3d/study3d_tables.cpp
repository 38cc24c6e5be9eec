// tables3d.md: our Tables V and VI, the reference check and the funnel.
#include <ostream>

#include "reports/3d/study3d_output.hpp"
#include "reports/study_markdown.hpp"
#include "support/text_formats.hpp"

namespace fc {

double ratio_to_ns_double(const Table5Row& row, const Method5& m) {
  const Method5* ns = row.method("ns", "double");
  return ns && ns->time_s > 0 ? m.time_s / ns->time_s : 0;
}

namespace {

std::string label(const Method5& m) { return m.name == "ns" ? "ns " + m.precision : m.name; }

std::string time_cell(const Method5& m) {
  std::string s = seconds_text(m.time_s);
  if (m.subsampled) s += "*";
  return s;
}

void write_table5(std::ostream& out, const Study3Result& r) {
  const Table5Row& first = r.table5.front();
  out << "## Table V: random triples, no pruning\n\n"
      << thousands(first.triples) << " seeded random triples of each object's " << first.contacts
      << " contacts (three distinct contacts each), mu = " << r.options.mu.get_str()
      << " circular cones; the peers on " << r.options.t5.facets
      << "-sided inscribed pyramids. Wall time in seconds with " << r.threads << " thread"
      << (r.threads == 1 ? "" : "s") << " (ns includes the plane intersection); * = run on a seeded subsample "
      << "(the first triples), time extrapolated to all; (x) = the time relative to ns in double.\n\n";
  std::vector<std::string> h = {"Object", "exact FC"};
  for (const Method5& m : first.methods) h.push_back(label(m));
  markdown_header(out, h);
  for (const Table5Row& row : r.table5) {
    std::vector<std::string> cells = {row.object, thousands(row.exact_force_closure)};
    for (const Method5& m : row.methods)
      cells.push_back(time_cell(m) + " (" + fixed_text(ratio_to_ns_double(row, m), 1) + "x)");
    markdown_row(out, cells);
  }
  out << "\n### Errors against the exact verdicts\n\n"
      << "Each cell: errors = linearization (peers: the exact verdict of the pyramid grasp the peer was given "
         "already differs; ns double: the exact verdict of its input rounded to double) + arithmetic; "
         "\"-\" for none. Subsampled methods count errors on the triples they ran on (in brackets).\n\n";
  h = {"Object"};
  for (const Method5& m : first.methods) h.push_back(label(m));
  markdown_header(out, h);
  for (const Table5Row& row : r.table5) {
    std::vector<std::string> cells = {row.object};
    for (const Method5& m : row.methods) {
      std::string c = m.errors ? thousands(m.errors) + " = " + thousands(m.errors_given) + " + " +
                                     thousands(m.errors_arithmetic)
                               : "-";
      if (m.subsampled) c += " [" + thousands(m.run_on) + "]";
      cells.push_back(c);
    }
    markdown_row(out, cells);
  }
  out << "\n### The exact verdicts checked\n\n"
      << "ns filtered is the truth; the independent hull-exact re-decides a seeded sample of at least "
      << thousands(r.options.t5.crosscheck) << " triples and every triple some method gets wrong. "
      << "A contradiction is a bug.\n\n";
  markdown_header(out, {"Object", "checked", "undecided by hull-exact", "contradictions", "cache"});
  for (const Table5Row& row : r.table5)
    markdown_row(out, {row.object, thousands(row.reference_checked), dash(row.reference_undecided),
                       row.reference_contradictions ? "**" + thousands(row.reference_contradictions) + "**" : "0",
                       row.cache_hit ? "hit (agrees)" : "written"});
  out << "\n";
}

void write_table6(std::ostream& out, const Study3Result& r) {
  const Table6Row& first = r.table6.front();
  out << "## Table VI: every triple, with and without pair pruning\n\n"
      << "All C(" << first.contacts << ", 3) = " << thousands(first.triples)
      << " triples of each object's contacts. With pruning: every pair is tested first (its time counts), a "
         "triple is a candidate if its three pairs were kept, and is tested (# exec) if its third cone crosses "
         "the contact plane. FC counts and # exec are those of the filtered (exact) run; times are wall seconds, "
         "double / filtered.\n\n";
  markdown_header(out, {"Object", "pairs kept", "pair rejection", "candidates", "# exec", "# FC",
                        "pruned (s)", "unpruned # exec", "unpruned (s)", "exec / time factor"});
  for (const Table6Row& row : r.table6) {
    const PrunedRun& p = row.pruned_filtered;
    const double time_factor = p.time_s > 0 ? row.unpruned_filtered.time_s / p.time_s : 0;
    markdown_row(out, {row.object, thousands(p.kept_pairs) + " / " + thousands(row.pairs),
                       pct_text(100 * row.pair_rejection()) + "%", thousands(p.candidate_triples),
                       thousands(p.tested_triples), thousands(p.force_closure),
                       seconds_text(row.pruned_double.time_s) + " / " + seconds_text(p.time_s),
                       thousands(row.triples),
                       seconds_text(row.unpruned_double.time_s) + " / " + seconds_text(row.unpruned_filtered.time_s),
                       fixed_text(row.exec_reduction(), 1) + "x / " + fixed_text(time_factor, 1) + "x"});
  }
  out << "\nIn double: ";
  bool first_row = true;
  for (const Table6Row& row : r.table6) {
    out << (first_row ? "" : "; ") << row.object << " " << thousands(row.pruned_double.force_closure)
        << " FC pruned, " << thousands(row.unpruned_double.force_closure) << " unpruned";
    first_row = false;
  }
  out << " (a difference would be an error of the double pruning or test).\n\n";
}

}  // namespace

void write_tables3d(std::ostream& out, const Study3Result& r) {
  out << "# The 3D study: Tables V and VI\n\n"
      << "Objects: ";
  for (std::size_t i = 0; i < r.objects.size(); ++i)
    out << (i ? ", " : "") << r.objects[i].name << " (" << r.objects[i].mesh.triangles.size() << " triangles)";
  out << "; " << r.options.contacts << " contacts each, seed " << r.options.seed << ". Run time "
      << fixed_text(r.wall_s, 1) << " s.\n\n";
  if (!r.table5.empty()) write_table5(out, r);
  if (!r.table6.empty()) write_table6(out, r);
}

}  // namespace fc
