#include "cli/mpi_study3d.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <vector>

#include "cli/mpi_cases.hpp"
#include "cli/mpi_world.hpp"

namespace fc::cli {

namespace {

using Json = nlohmann::json;

// The rows travel whole (every field the writers and figures read), so
// rank 0's result is the one-process result but for the measured times.
Json method_json(const Method5& m) {
  return {{"name", m.name},
          {"precision", m.precision},
          {"run_on", m.run_on},
          {"subsampled", m.subsampled},
          {"measured_s", m.measured_s},
          {"time_s", m.time_s},
          {"counts", {m.force_closure, m.errors, m.errors_given, m.errors_arithmetic, m.false_force_closure,
                      m.missed_force_closure}},
          {"wrong", m.wrong},
          {"wrong_given", m.wrong_given}};
}

Method5 method_from_json(const Json& j) {
  Method5 m;
  m.name = j.at("name").get<std::string>();
  m.precision = j.at("precision").get<std::string>();
  m.run_on = j.at("run_on").get<std::uint64_t>();
  m.subsampled = j.at("subsampled").get<bool>();
  m.measured_s = j.at("measured_s").get<double>();
  m.time_s = j.at("time_s").get<double>();
  const Json& c = j.at("counts");
  std::uint64_t* counts[] = {&m.force_closure, &m.errors, &m.errors_given, &m.errors_arithmetic,
                             &m.false_force_closure, &m.missed_force_closure};
  for (std::size_t k = 0; k < 6; ++k) *counts[k] = c.at(k).get<std::uint64_t>();
  m.wrong = j.at("wrong").get<std::vector<Triple3>>();
  m.wrong_given = j.at("wrong_given").get<std::vector<std::uint8_t>>();
  return m;
}

Json table5_json(const Table5Row& r) {
  Json methods = Json::array();
  for (const Method5& m : r.methods) methods.push_back(method_json(m));
  return {{"object", r.object},
          {"counts", {r.contacts, r.triples, r.exact_force_closure, r.reference_checked, r.reference_undecided,
                      r.reference_contradictions}},
          {"cache_hit", r.cache_hit},
          {"contradictions", r.contradictions},
          {"methods", methods}};
}

Table5Row table5_from_json(const Json& j) {
  Table5Row r;
  r.object = j.at("object").get<std::string>();
  const Json& c = j.at("counts");
  std::uint64_t* counts[] = {&r.contacts, &r.triples, &r.exact_force_closure, &r.reference_checked,
                             &r.reference_undecided, &r.reference_contradictions};
  for (std::size_t k = 0; k < 6; ++k) *counts[k] = c.at(k).get<std::uint64_t>();
  r.cache_hit = j.at("cache_hit").get<bool>();
  r.contradictions = j.at("contradictions").get<std::vector<Triple3>>();
  for (const Json& m : j.at("methods")) r.methods.push_back(method_from_json(m));
  return r;
}

Json pruned_json(const PrunedRun& p) {
  return {p.kept_pairs, p.candidate_triples, p.tested_triples, p.force_closure, p.fallbacks, p.time_s};
}
PrunedRun pruned_from_json(const Json& j) {
  PrunedRun p;
  p.kept_pairs = j.at(0).get<std::uint64_t>();
  p.candidate_triples = j.at(1).get<std::uint64_t>();
  p.tested_triples = j.at(2).get<std::uint64_t>();
  p.force_closure = j.at(3).get<std::uint64_t>();
  p.fallbacks = j.at(4).get<std::uint64_t>();
  p.time_s = j.at(5).get<double>();
  return p;
}
Json unpruned_json(const UnprunedRun& u) { return {u.force_closure, u.fallbacks, u.time_s}; }
UnprunedRun unpruned_from_json(const Json& j) {
  UnprunedRun u;
  u.force_closure = j.at(0).get<std::uint64_t>();
  u.fallbacks = j.at(1).get<std::uint64_t>();
  u.time_s = j.at(2).get<double>();
  return u;
}

Json table6_json(const Table6Row& r) {
  return {{"object", r.object},
          {"counts", {r.contacts, r.pairs, r.triples}},
          {"pruned", {pruned_json(r.pruned_filtered), pruned_json(r.pruned_double)}},
          {"unpruned", {unpruned_json(r.unpruned_filtered), unpruned_json(r.unpruned_double)}}};
}

Table6Row table6_from_json(const Json& j) {
  Table6Row r;
  r.object = j.at("object").get<std::string>();
  const Json& c = j.at("counts");
  r.contacts = c.at(0).get<std::uint64_t>();
  r.pairs = c.at(1).get<std::uint64_t>();
  r.triples = c.at(2).get<std::uint64_t>();
  r.pruned_filtered = pruned_from_json(j.at("pruned").at(0));
  r.pruned_double = pruned_from_json(j.at("pruned").at(1));
  r.unpruned_filtered = unpruned_from_json(j.at("unpruned").at(0));
  r.unpruned_double = unpruned_from_json(j.at("unpruned").at(1));
  return r;
}

}  // namespace

std::optional<Study3Result> run_study3d_on_ranks(const Study3Options& options, const Study3Callbacks& callbacks) {
  const auto t0 = std::chrono::steady_clock::now();
  const mpi::World w = mpi::world();
  Study3Options part = options;
  part.part = static_cast<std::size_t>(w.rank);
  part.parts = static_cast<std::size_t>(w.size);

  // Which rows a rank ran: the units of Study3Options::part, renumbered here
  // the same way.
  auto ran = [&](std::size_t unit) { return unit % part.parts == part.part; };
  Study3Result result;
  std::vector<std::string> log;
  const std::optional<std::vector<std::string>> reports = mpi::gather_case_reports([&] {
    Study3Callbacks mine = callbacks;
    if (w.rank != 0) {  // one progress line (rank 0's); the others' log lines go to rank 0 with the rows
      mine.progress = nullptr;
      mine.log = [&log](const std::string& line) { log.push_back(line); };
    }
    result = run_study3d(part, mine);
    Json report = {{"table5", Json::array()}, {"table6", Json::array()}, {"log", log}};
    std::size_t unit = 0;
    for (std::size_t i = 0; i < result.objects.size(); ++i) {
      if (options.table5 && ran(unit++)) report["table5"].push_back({i, table5_json(result.table5.at(i))});
      if (options.table6 && ran(unit++)) report["table6"].push_back({i, table6_json(result.table6.at(i))});
    }
    return report.dump();
  });
  if (!reports) return std::nullopt;

  for (std::size_t r = 1; r < reports->size(); ++r) {  // rank 0's rows are in place
    const Json report = Json::parse((*reports)[r]);
    for (const Json& row : report.at("table5")) result.table5.at(row.at(0).get<std::size_t>()) = table5_from_json(row.at(1));
    for (const Json& row : report.at("table6")) result.table6.at(row.at(0).get<std::size_t>()) = table6_from_json(row.at(1));
    if (callbacks.log)
      for (const Json& line : report.at("log")) callbacks.log(line.get<std::string>());
  }
  result.options = options;  // the whole study's, not rank 0's share
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace fc::cli
