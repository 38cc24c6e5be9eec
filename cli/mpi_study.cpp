#include "cli/mpi_study.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/mpi_cases.hpp"
#include "cli/mpi_world.hpp"

namespace fc::cli {

namespace {

using Json = nlohmann::json;

// What a rank measured for one case; the case's contacts are not sent, as
// rank 0 samples the same ones (study_contact_sets is a function of the
// options).
Json case_json(std::size_t index, const CaseResult& c) {
  Json kernels = Json::array();
  for (const KernelCaseResult& k : c.kernels)
    kernels.push_back({{"kernel", k.kernel}, {"time_s", k.time_s}, {"force_closure", k.force_closure},
                       {"errors", k.errors}, {"input_rounding", k.errors_input_rounding},
                       {"arithmetic", k.errors_arithmetic}, {"false_fc", k.false_force_closure},
                       {"missed_fc", k.missed_force_closure}, {"wrong", k.wrong_examples}});
  std::string verdicts(c.exact_verdicts.size(), '0');
  for (std::size_t i = 0; i < verdicts.size(); ++i) verdicts[i] = static_cast<char>('0' + c.exact_verdicts[i]);
  return {{"index", index}, {"checksum", c.contact_checksum}, {"triples", c.triples},
          {"exact_fc", c.exact_force_closure}, {"cache_hit", c.cache_hit}, {"exact_time_s", c.exact_time_s},
          {"verdicts", verdicts}, {"kernels", kernels}};
}

CaseResult case_from_json(const Json& j, const ContactSet& set) {
  CaseResult c;
  c.object = set.object;
  c.mu = set.mu;
  c.seed = set.seed;
  c.contacts = set.contacts;
  c.n = static_cast<int>(set.contacts.size());
  c.contact_checksum = j.at("checksum").get<std::uint64_t>();
  c.triples = j.at("triples").get<std::uint64_t>();
  c.exact_force_closure = j.at("exact_fc").get<std::uint64_t>();
  c.cache_hit = j.at("cache_hit").get<bool>();
  c.exact_time_s = j.at("exact_time_s").get<double>();
  for (char v : j.at("verdicts").get<std::string>()) c.exact_verdicts.push_back(static_cast<std::uint8_t>(v - '0'));
  for (const Json& k : j.at("kernels")) {
    KernelCaseResult r;
    r.kernel = k.at("kernel").get<std::string>();
    r.time_s = k.at("time_s").get<double>();
    r.force_closure = k.at("force_closure").get<std::uint64_t>();
    r.errors = k.at("errors").get<std::uint64_t>();
    r.errors_input_rounding = k.at("input_rounding").get<std::uint64_t>();
    r.errors_arithmetic = k.at("arithmetic").get<std::uint64_t>();
    r.false_force_closure = k.at("false_fc").get<std::uint64_t>();
    r.missed_force_closure = k.at("missed_fc").get<std::uint64_t>();
    r.wrong_examples = k.at("wrong").get<std::vector<std::uint64_t>>();
    c.kernels.push_back(std::move(r));
  }
  return c;
}

Json counters_json(const StudyCounters& c) {
  return {c.exact_evaluations, c.rounded_evaluations, c.cache_hits, c.cache_misses, c.cache_rebuilds, c.cache_writes};
}

void add_counters(StudyCounters& c, const Json& j) {
  c.exact_evaluations += j.at(0).get<std::uint64_t>();
  c.rounded_evaluations += j.at(1).get<std::uint64_t>();
  c.cache_hits += j.at(2).get<std::uint64_t>();
  c.cache_misses += j.at(3).get<std::uint64_t>();
  c.cache_rebuilds += j.at(4).get<std::uint64_t>();
  c.cache_writes += j.at(5).get<std::uint64_t>();
}

}  // namespace

std::optional<StudyResult> run_study_on_ranks(const StudyOptions& options, const StudyCallbacks& callbacks) {
  const auto t0 = std::chrono::steady_clock::now();
  const mpi::World w = mpi::world();
  const std::vector<ContactSet> sets = study_contact_sets(options);

  const std::vector<std::size_t> mine = mpi::my_cases(sets.size());
  StudyOptions part = options;
  part.contact_sets.clear();
  for (std::size_t i : mine) part.contact_sets.push_back(sets[i]);
  StudyResult result;
  const std::optional<std::vector<std::string>> reports = mpi::gather_case_reports([&] {
    Json report = {{"cases", Json::array()}, {"counters", counters_json({})}, {"log", Json::array()}};
    if (!mine.empty()) {  // no cases: a study of none (an empty contact_sets would mean all of them)
      result = run_study(part, w.rank == 0 ? callbacks : StudyCallbacks{});
      for (std::size_t k = 0; k < mine.size(); ++k) report["cases"].push_back(case_json(mine[k], result.cases[k]));
      report["counters"] = counters_json(result.counters);
      report["log"] = result.cache_messages;
    }
    return report.dump();
  });
  if (!reports) return std::nullopt;

  StudyResult all;
  all.kernel_names = result.kernel_names;
  all.threads = result.threads;
  all.n = result.n;
  all.seed = result.seed;
  all.cases.resize(sets.size());
  for (const std::string& text : *reports) {
    const Json r = Json::parse(text);
    for (const Json& c : r.at("cases")) {
      const std::size_t i = c.at("index").get<std::size_t>();
      all.cases.at(i) = case_from_json(c, sets.at(i));
    }
    add_counters(all.counters, r.at("counters"));
    for (const Json& line : r.at("log")) all.cache_messages.push_back(line.get<std::string>());
  }
  all.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return all;
}

}  // namespace fc::cli
