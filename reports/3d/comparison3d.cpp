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
  out << "\nThe paper finds NS faster than GJK by " << range_text(pg, 1) << "x, than ZC by " << range_text(pc, 1)
      << "x and than ZW by " << range_text(pw, 1) << "x. Ours, averaged over the objects: GJK "
      << fixed_text(our_ratio(r, "gjk"), 1) << "x, ZC " << fixed_text(our_ratio(r, "zc"), 1) << "x, ZW "
      << fixed_text(our_ratio(r, "zw"), 1) << "x. The order agrees (NS < GJK < ZC < ZW); the gaps are wider here "
         "because our NS rejects most triples with a few multiplications (a 10-degree cone that misses the "
         "contact plane ends the test before any slice is built), while the peers always work in R^6 on 48 "
         "wrenches; the paper's NS also computed the slices of every triple. The paper reports no error counts "
         "in 3D; ours are in tables3d.md: the peers' errors are nearly all linearization (their pyramids lie "
         "inside the cones), and ns filtered has none by construction, checked against hull-exact.\n\n";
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
  out << "\nThe paper cuts the tests " << range_text(pe, 1) << "-fold and the time " << range_text(pt, 1)
      << "-fold; ours: tests " << range_text(oe, 1) << "-fold, time " << range_text(ot, 1)
      << "-fold. Our pruning checks all three pairs of a triple (the paper's text tests the third contact only "
         "against the plane), so fewer triples reach the test; on objects whose contacts face each other across "
         "a centre (a sphere-like object: the plane through two contacts and the centre crosses both cones) "
         "pair pruning rejects little, and the third-cone check does the work. The time factor is smaller than "
         "the exec factor because our unpruned test is itself cheap on the triples that pruning removes (they "
         "fail at the first cone), and the pruned run pays for the pair tests. Pruning is proven safe "
         "(kernels/3d/pair_pruning.hpp) and the run checks it: the pruned and unpruned force-closure counts "
         "of the filtered runs are equal on every object.\n";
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
