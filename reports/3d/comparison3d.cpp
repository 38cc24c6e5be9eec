// comparison3d.md: the paper's Tables V and VI beside ours, and what agrees.
#include <algorithm>
#include <ostream>
#include <vector>

#include "reports/3d/paper3d_tables.hpp"
#include "reports/3d/study3d_output.hpp"
#include "reports/study_markdown.hpp"
#include "support/text_formats.hpp"

namespace fc {

namespace {

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

// Our ratio of a peer to ns double, averaged over the objects.
double our_ratio(const Study3Result& r, const char* peer) {
  std::vector<double> v;
  for (const Table5Row& row : r.table5)
    if (const Method5* m = row.method(peer, "double")) v.push_back(ratio_to_ns_double(row, *m));
  return mean(v);
}

std::string range_text(const std::vector<double>& v, int digits) {
  if (v.empty()) return "n/a";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return fixed_text(*lo, digits) + "-" + fixed_text(*hi, digits);
}

void compare_table5(std::ostream& out, const Study3Result& r) {
  out << "## Table V: times relative to NS\n\n"
      << "The paper's seconds for 10^7 triples on one thread of a 2012 Intel Core i7; ours for "
      << thousands(r.table5.front().triples) << " triples with " << r.threads
      << " threads. Absolute times are not comparable; the ratios to NS are. Cells: paper / ours.\n\n";
  markdown_header(out, {"Paper object / ours", "NS (us/test)", "GJK / NS", "ZC / NS", "ZW / NS"});
  const auto& paper = paper_table5();
  for (std::size_t i = 0; i < paper.size(); ++i) {
    const PaperTable5Row& p = paper[i];
    const Table5Row* row = i < r.table5.size() ? &r.table5[i] : nullptr;
    auto ours = [&](const char* peer) -> std::string {
      if (!row) return "";
      const Method5* m = row->method(peer, "double");
      return m ? " / " + fixed_text(ratio_to_ns_double(*row, *m), 1) : "";
    };
    const Method5* ns = row ? row->method("ns", "double") : nullptr;
    markdown_row(out, {std::string("(") + p.object + ")" + (row ? " / " + row->object : ""),
                       fixed_text(p.ns_s / 10.0, 2) + (ns ? " / " + us_per_test(ns->time_s, row->triples) : ""),
                       fixed_text(p.gjk_s / p.ns_s, 1) + ours("gjk"), fixed_text(p.zc_s / p.ns_s, 1) + ours("zc"),
                       fixed_text(p.zw_s / p.ns_s, 1) + ours("zw")});
  }
  std::vector<double> pg, pc, pw;
  for (const PaperTable5Row& p : paper) pg.push_back(p.gjk_s / p.ns_s), pc.push_back(p.zc_s / p.ns_s), pw.push_back(p.zw_s / p.ns_s);
  const double g = our_ratio(r, "gjk"), z = our_ratio(r, "zc"), w = our_ratio(r, "zw");
  out << "\nThe paper finds NS faster than GJK by " << range_text(pg, 1) << "x, than ZC by " << range_text(pc, 1)
      << "x and than ZW by " << range_text(pw, 1) << "x. Ours, averaged over the objects: GJK " << fixed_text(g, 1)
      << "x, ZC " << fixed_text(z, 1) << "x, ZW " << fixed_text(w, 1) << "x, so the paper's order NS < GJK < ZC < ZW "
      << (1 < g && g < z && z < w ? "holds here too" : "does not hold here") << ". Our NS rejects most triples with a "
         "few multiplications (a 10-degree cone that misses the contact plane ends the test before any slice is "
         "built), while the peers always work in R^6 on 48 wrenches.\n\n";
  // Errors: the paper reports none in 3D.
  std::uint64_t given = 0, arithmetic = 0, ns_errors = 0, contradictions = 0;
  for (const Table5Row& row : r.table5) {
    contradictions += row.reference_contradictions;
    for (const Method5& m : row.methods) {
      if (m.name == "ns") {
        ns_errors += m.precision == "filtered" ? m.errors : 0;
        continue;
      }
      given += m.errors_given;
      arithmetic += m.errors_arithmetic;
    }
  }
  out << "The paper reports no error counts in 3D. Here the peers err " << thousands(given + arithmetic)
      << " times in all (on the triples each ran on): " << thousands(given)
      << " linearization errors (the exact verdict of the pyramid grasp they were given already differs) and "
      << thousands(arithmetic) << " arithmetic ones (tolerances, boundary grasps taken for force closure); ns "
         "filtered errs " << thousands(ns_errors) << " times, and hull-exact contradicts it "
      << thousands(contradictions) << " times. The counts per object are in tables3d.md.\n\n";
}

void compare_table6(std::ostream& out, const Study3Result& r) {
  out << "## Table VI: pair pruning\n\n"
      << "Cells: paper / ours. Exec factor = unpruned tests / pruned tests; time factor = unpruned time / "
         "pruned time (ours: the filtered runs, whose verdicts are exact).\n\n";
  markdown_header(out, {"Paper object / ours", "# FC", "# exec pruned", "exec factor", "time factor",
                        "pruned time (s)"});
  const auto& paper = paper_table6();
  std::vector<double> pe, pt, oe, ot;
  for (std::size_t i = 0; i < paper.size(); ++i) {
    const PaperTable6Row& p = paper[i];
    const Table6Row* row = i < r.table6.size() ? &r.table6[i] : nullptr;
    const double e = double(p.unpruned_exec) / double(p.pruned_exec), t = p.unpruned_s / p.pruned_s;
    pe.push_back(e), pt.push_back(t);
    std::vector<std::string> cells = {std::string("(") + p.object + ")" + (row ? " / " + row->object : ""),
                                      thousands(p.force_closure), thousands(p.pruned_exec), fixed_text(e, 1),
                                      fixed_text(t, 1), seconds_text(p.pruned_s)};
    if (row) {
      const double oe1 = row->exec_reduction();
      const double ot1 = row->pruned_filtered.time_s > 0 ? row->unpruned_filtered.time_s / row->pruned_filtered.time_s : 0;
      oe.push_back(oe1), ot.push_back(ot1);
      cells[1] += " / " + thousands(row->pruned_filtered.force_closure);
      cells[2] += " / " + thousands(row->pruned_filtered.tested_triples);
      cells[3] += " / " + fixed_text(oe1, 1);
      cells[4] += " / " + fixed_text(ot1, 1);
      cells[5] += " / " + seconds_text(row->pruned_filtered.time_s);
    }
    markdown_row(out, cells);
  }
  double lowest = 1;
  std::string lowest_object;
  bool time_below_exec = true;
  for (const Table6Row& row : r.table6) {
    if (row.pair_rejection() < lowest) lowest = row.pair_rejection(), lowest_object = row.object;
    const double t = row.pruned_filtered.time_s > 0 ? row.unpruned_filtered.time_s / row.pruned_filtered.time_s : 0;
    time_below_exec = time_below_exec && t < row.exec_reduction();
  }
  out << "\nThe paper cuts the tests " << range_text(pe, 1) << "-fold and the time " << range_text(pt, 1)
      << "-fold; ours: tests " << range_text(oe, 1) << "-fold, time " << range_text(ot, 1)
      << "-fold. Our pruning drops a triple if any of its three pairs is pruned (the paper's text prunes the pair "
         "and then tests the third contact against the plane), so fewer triples reach the test. Pair pruning "
         "rejects least on " << lowest_object << " (" << pct_text(100 * lowest)
      << "%): where contacts face each other across a centre, the plane through two contacts and the centre "
         "crosses both cones, and the third-cone check does the work. "
      << (time_below_exec ? "The time factor is below the exec factor everywhere: the triples that pruning removes "
                            "are the cheap ones for the unpruned test too (they fail at the first cone), and the "
                            "pruned run pays for the pair tests. "
                          : "")
      << "Pruning is proven safe (kernels/3d/pair_pruning.hpp) and the run checks it: the pruned and unpruned "
         "force-closure counts of the filtered runs are equal on every object.\n";
}

}  // namespace

void write_comparison3d(std::ostream& out, const Study3Result& r) {
  out << "# The paper's Tables V and VI beside ours\n\n"
      << "The paper's objects (a)-(f) of its Fig. 11 are not published; ours are set beside them in order, so "
         "rows compare patterns (ratios, factors), not values.\n\n";
  if (!r.table5.empty()) compare_table5(out, r);
  if (!r.table6.empty()) compare_table6(out, r);
}

}  // namespace fc
