#include "reports/3d/study3d.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "support/parallel.hpp"

namespace fc {

Study3Result run_study3d(const Study3Options& options, const Study3Callbacks& cb) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.contacts < 3) throw std::invalid_argument("the 3D study needs at least 3 contacts per object");
  if (options.mu <= 0) throw std::invalid_argument("friction coefficient " + options.mu.get_str() + " is not > 0");
  Study3Result r;
  r.options = options;
  r.threads = resolve_thread_count(options.threads);
  r.objects = study_objects3(options.objects, options.contacts, options.seed, options.mesh_files);
  Table5Options t5 = options.t5;
  t5.seed = options.seed;
  t5.threads = options.threads;
  Table6Options t6 = options.t6;
  t6.threads = options.threads;
  const std::size_t count = r.objects.size();
  if (options.parts == 0 || options.part >= options.parts) throw std::invalid_argument("bad share of the 3D study");
  std::size_t unit = 0;  // Study3Options::part's numbering
  auto mine = [&] { return unit++ % options.parts == options.part; };
  for (std::size_t i = 0; i < count; ++i) {
    const Object3Input& o = r.objects[i];
    const std::string prefix = "[" + std::to_string(i + 1) + "/" + std::to_string(count) + "] " + o.name + " ";
    auto progress = [&](const std::string& table) {
      return [&cb, p = prefix + table](const std::string& stage, std::uint64_t done, std::uint64_t total) {
        if (cb.progress) cb.progress(p + " " + stage, done, total);
      };
    };
    if (options.table5 && !mine()) {
      r.table5.emplace_back();
      r.table5.back().object = o.name;
    } else if (options.table5) {
      r.table5.push_back(run_table5(o, options.mu, t5, progress("table V"), cb.log));
      const Table5Row& row = r.table5.back();
      if (cb.log) {
        char line[256];
        std::snprintf(line, sizeof line,
                      "%s: table V, %llu triples, %llu force closure; hull-exact checked %llu (%llu undecided, "
                      "%llu contradictions)",
                      o.name.c_str(), static_cast<unsigned long long>(row.triples),
                      static_cast<unsigned long long>(row.exact_force_closure),
                      static_cast<unsigned long long>(row.reference_checked),
                      static_cast<unsigned long long>(row.reference_undecided),
                      static_cast<unsigned long long>(row.reference_contradictions));
        cb.log(line);
      }
    }
    if (options.table6 && !mine()) {
      r.table6.emplace_back();
      r.table6.back().object = o.name;
    } else if (options.table6) {
      r.table6.push_back(run_table6(o, options.mu, t6, progress("table VI")));
      const Table6Row& row = r.table6.back();
      if (cb.log) {
        char line[256];
        std::snprintf(line, sizeof line,
                      "%s: table VI, %llu triples, %llu tested with pruning, %llu force closure; %.3f s pruned, "
                      "%.3f s unpruned (filtered)",
                      o.name.c_str(), static_cast<unsigned long long>(row.triples),
                      static_cast<unsigned long long>(row.pruned_filtered.tested_triples),
                      static_cast<unsigned long long>(row.pruned_filtered.force_closure), row.pruned_filtered.time_s,
                      row.unpruned_filtered.time_s);
        cb.log(line);
      }
    }
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace fc
