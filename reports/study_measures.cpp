#include "reports/study_measures.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "support/text_formats.hpp"

namespace fc {

std::string kernel_label(const std::string& kernel) {
  static const std::map<std::string, std::string> paper = {{"ns", "NS"},   {"bm", "BM"}, {"llc", "LLC"},
                                                           {"gjk", "GJK"}, {"liu", "Liu"}, {"zc", "ZC"},
                                                           {"zw", "ZW"}};
  const auto it = paper.find(ascii_lower(kernel));
  return it == paper.end() ? kernel : it->second;
}

double pct_of_ns(const CaseResult& c, const KernelCaseResult& k) {
  const KernelCaseResult* ns = c.kernel("ns");
  if (!ns || !(ns->time_s > 0)) return std::numeric_limits<double>::quiet_NaN();
  return 100.0 * k.time_s / ns->time_s;
}

double mean_pct_of_ns(const StudyResult& r, const mpq_class& mu, const std::string& kernel) {
  double sum = 0;
  int count = 0;
  for (const CaseResult* c : cases_of(r, mu)) {
    const KernelCaseResult* k = c->kernel(kernel);
    if (!k) continue;
    const double p = pct_of_ns(*c, *k);
    if (!std::isfinite(p)) return std::numeric_limits<double>::quiet_NaN();
    sum += p;
    ++count;
  }
  return count ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

bool has_ns(const StudyResult& r) {
  for (const std::string& k : r.kernel_names)
    if (ascii_lower(k) == "ns") return true;
  return false;
}

std::vector<const CaseResult*> cases_of(const StudyResult& r, const mpq_class& mu) {
  std::vector<const CaseResult*> out;
  for (const CaseResult& c : r.cases)
    if (c.mu == mu) out.push_back(&c);
  return out;
}

std::uint64_t total_errors(const StudyResult& r, const mpq_class& mu, const std::string& kernel,
                           std::uint64_t* input, std::uint64_t* arithmetic) {
  std::uint64_t e = 0, in = 0, ar = 0;
  for (const CaseResult* c : cases_of(r, mu))
    if (const KernelCaseResult* k = c->kernel(kernel)) {
      e += k->errors;
      in += k->errors_input_rounding;
      ar += k->errors_arithmetic;
    }
  if (input) *input = in;
  if (arithmetic) *arithmetic = ar;
  return e;
}

}  // namespace fc
