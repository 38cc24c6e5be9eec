#include "reports/study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "corpus/test_objects.hpp"
#include "corpus/input_rounding.hpp"
#include "kernels/error_cause.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/batch/force_closure_batch.hpp"
#include "predicates/number_types.hpp"
#include "support/parallel.hpp"
#include "support/text_formats.hpp"
#include "reports/verdict_cache.hpp"

namespace fc {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


// Everything one contact set needs, shared by the phases of a case.
struct CaseRun {
  const StudyOptions& options;
  const StudyCallbacks& callbacks;
  StudyCounters& counters;
  int threads;
  std::size_t case_index, case_count;
  CaseResult& out;

  void progress(const std::string& stage, std::uint64_t done, std::uint64_t total) const {
    if (!callbacks.progress) return;
    StudyProgress p;
    p.case_index = case_index;
    p.case_count = case_count;
    p.object = out.object;
    p.mu = out.mu_text();
    p.stage = stage;
    p.done = done;
    p.total = total;
    callbacks.progress(p);
  }
};

void log(const StudyCallbacks& cb, StudyResult& result, const std::string& line, bool cache_news) {
  if (cache_news) result.cache_messages.push_back(line);
  if (cb.log) cb.log(line);
}

// The exact reference through the batch API (kernels/batch/force_closure_batch.hpp):
// hull-exact at precision exact on many grasps in one call. The grasps of a
// thread are kept between calls, so that filling them in reuses their numbers.
void exact_batch(const std::vector<Grasp>& grasps, std::size_t count, std::vector<Verdict>& verdicts) {
  verdicts.resize(count);
  force_closure(Span<const Grasp>(grasps.data(), count), Span<Verdict>(verdicts.data(), count), "hull-exact",
                PrecisionChoice{PrecisionChoice::Kind::Exact});
}

// The exact verdict of every triple, one byte each, in parallel over the
// pairs (i, j) (each item is the batch of the triples (i, j, k)).
std::vector<std::uint8_t> exact_verdicts(const CaseRun& run) {
  const std::size_t n = static_cast<std::size_t>(run.out.n);
  const std::vector<Contact>& contacts = run.out.contacts;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t i = 0; i + 2 < n; ++i)
    for (std::size_t j = i + 1; j + 1 < n; ++j) pairs.emplace_back(i, j);
  std::vector<std::uint8_t> v(run.out.triples, 0);
  std::atomic<std::uint64_t> done{0};
  const std::uint64_t total = run.out.triples;
  run.progress("exact", 0, total);
  parallel_sum(
      pairs.size(), run.threads,
      [&](std::size_t item) -> std::uint64_t {
        const auto [i, j] = pairs[item];
        thread_local std::vector<Grasp> grasps;
        thread_local std::vector<Verdict> verdicts;
        const std::size_t count = n - 1 - j;
        if (grasps.size() < count) grasps.resize(count);
        for (std::size_t k = j + 1; k < n; ++k) {
          Grasp& g = grasps[k - j - 1];
          g.contacts[0] = contacts[i];
          g.contacts[1] = contacts[j];
          g.contacts[2] = contacts[k];
        }
        exact_batch(grasps, count, verdicts);
        std::uint64_t idx = triple_index(n, i, j, j + 1), fc = 0;
        for (std::size_t t = 0; t < count; ++t) {
          const bool f = verdicts[t] == Verdict::ForceClosure;
          v[idx++] = f;
          fc += f;
        }
        done.fetch_add(count, std::memory_order_relaxed);
        return fc;
      },
      [&] { run.progress("exact", done.load(std::memory_order_relaxed), total); });
  run.progress("exact", total, total);
  return v;
}

// Times one kernel over all triples (best of `passes`) and leaves its
// verdicts in `verdicts`.
double time_kernel(const CaseRun& run, const StudyKernel& kernel, const std::vector<ConeContact<double>>& cd,
                   std::vector<std::uint8_t>& verdicts, std::uint64_t& force_closure) {
  const std::size_t n = cd.size();
  std::vector<std::uint64_t> offset(n, 0);
  for (std::size_t i = 0; i < n; ++i) offset[i] = choose3(n) - choose3(n - i);
  verdicts.assign(run.out.triples, 0);
  const std::string stage = "kernel " + kernel.name;
  const int passes = std::max(1, run.options.timing_passes);
  double best = std::numeric_limits<double>::infinity();
  const DoubleKernelFn fn = kernel.fn;
  double spent = 0;
  for (int pass = 0; pass < passes || (spent < run.options.min_timing_s && pass < 50); ++pass) {
    // Progress is reported on the first pass only (later ones repeat it).
    std::atomic<std::uint64_t> done{0};
    const std::uint64_t total = run.out.triples;
    const bool report = pass == 0;
    if (report) run.progress(stage, 0, total);
    const auto t0 = Clock::now();
    force_closure = parallel_sum(
        n, run.threads,
        [&](std::size_t i) -> std::uint64_t {
          ConeGrasp<double> g;
          g.c[0] = cd[i];
          std::uint8_t* out = verdicts.data() + offset[i];
          std::uint64_t fc = 0;
          for (std::size_t j = i + 1; j < n; ++j) {
            g.c[1] = cd[j];
            for (std::size_t k = j + 1; k < n; ++k) {
              g.c[2] = cd[k];
              const bool f = fn(g);
              *out++ = f;
              fc += f;
            }
          }
          done.fetch_add(choose2(n - 1 - i), std::memory_order_relaxed);
          return fc;
        },
        [&] {
          if (report) run.progress(stage, done.load(std::memory_order_relaxed), total);
        });
    const double t = seconds_since(t0);
    best = std::min(best, t);
    spent += t;
    if (report) run.progress(stage, total, total);
  }
  return best;
}

std::vector<std::uint64_t> spread(const std::vector<std::uint64_t>& all, std::size_t k) {
  if (all.size() <= k) return all;
  std::vector<std::uint64_t> out;
  for (std::size_t q = 0; q < k; ++q) out.push_back(all[q * all.size() / k]);
  return out;
}

void run_case(CaseRun& run, const std::vector<StudyKernel>& kernels, StudyResult& result) {
  CaseResult& cr = run.out;
  const std::size_t n = static_cast<std::size_t>(cr.n);

  // 1. The exact verdicts: from the cache, or computed (and cached).
  VerdictKey key;
  key.object = cr.object;
  key.mu = cr.mu_text();
  key.seed = cr.seed;
  key.n = cr.n;
  key.contacts = cr.contact_checksum;
  std::vector<std::uint8_t> exact;
  std::string path;
  if (!run.options.cache_dir.empty()) {
    path = (std::filesystem::path(run.options.cache_dir) / key.file_name()).string();
    const CacheLoad load = load_verdicts(path, key, exact);
    if (load.status == CacheLoadStatus::Loaded) {
      cr.cache_hit = true;
      ++run.counters.cache_hits;
    } else if (load.status == CacheLoadStatus::Missing) {
      ++run.counters.cache_misses;
    } else {
      ++run.counters.cache_rebuilds;
      log(run.callbacks, result, "verdict cache: refusing " + path + ": " + load.reason + "; rebuilding it", true);
    }
  }
  if (!cr.cache_hit) {
    const auto t0 = Clock::now();
    exact = exact_verdicts(run);
    cr.exact_time_s = seconds_since(t0);
    run.counters.exact_evaluations += cr.triples;
    if (!path.empty()) {
      try {
        store_verdicts(path, key, exact);
        ++run.counters.cache_writes;
      } catch (const std::exception& e) {
        log(run.callbacks, result, std::string("verdict cache: not written: ") + e.what(), true);
      }
    }
  }
  cr.exact_force_closure = 0;
  for (std::uint8_t v : exact) cr.exact_force_closure += v;

  // 2. Every kernel in double, timed; its disagreements with the truth.
  std::vector<ConeContact<double>> cd;
  cd.reserve(n);
  for (const Contact& c : cr.contacts) cd.push_back(to_cone_contact<double>(c));
  std::vector<std::uint8_t> verdicts;
  std::vector<std::vector<std::uint64_t>> wrong(kernels.size());
  for (std::size_t k = 0; k < kernels.size(); ++k) {
    KernelCaseResult kr;
    kr.kernel = kernels[k].name;
    kr.time_s = time_kernel(run, kernels[k], cd, verdicts, kr.force_closure);
    for (std::uint64_t t = 0; t < cr.triples; ++t) {
      if (verdicts[t] == exact[t]) continue;
      wrong[k].push_back(t);
      if (verdicts[t]) ++kr.false_force_closure; else ++kr.missed_force_closure;
    }
    kr.errors = wrong[k].size();
    kr.wrong_examples = spread(wrong[k], run.options.wrong_examples);
    cr.kernels.push_back(std::move(kr));
  }

  // 3. The split: the exact verdict of each wrong triple's rounded grasp.
  if (run.options.keep_exact_verdicts) cr.exact_verdicts = exact;
  if (!run.options.split_errors) return;
  std::vector<std::uint64_t> all;
  for (const auto& w : wrong) all.insert(all.end(), w.begin(), w.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (all.empty()) return;
  std::vector<Contact> rc;
  rc.reserve(n);
  for (const Contact& c : cr.contacts) rc.push_back(rounded_contact(c));
  std::vector<std::uint8_t> flips(all.size(), 0);  // rounded verdict != exact verdict
  // Items of a few hundred triples, one batch call each.
  constexpr std::size_t kSplitBatch = 256;
  const std::size_t items = (all.size() + kSplitBatch - 1) / kSplitBatch;
  std::atomic<std::uint64_t> done{0};
  run.progress("split", 0, all.size());
  parallel_sum(
      items, run.threads,
      [&](std::size_t item) -> std::uint64_t {
        const std::size_t begin = item * kSplitBatch, count = std::min(kSplitBatch, all.size() - begin);
        thread_local std::vector<Grasp> grasps;
        thread_local std::vector<Verdict> verdicts;
        if (grasps.size() < count) grasps.resize(count);
        for (std::size_t t = 0; t < count; ++t) {
          const auto ijk = triple_at(n, all[begin + t]);
          for (int c = 0; c < 3; ++c) grasps[t].contacts[c] = rc[ijk[c]];
        }
        exact_batch(grasps, count, verdicts);
        for (std::size_t t = 0; t < count; ++t)
          flips[begin + t] = (verdicts[t] == Verdict::ForceClosure) != (exact[all[begin + t]] != 0);
        done.fetch_add(count, std::memory_order_relaxed);
        return 0;
      },
      [&] { run.progress("split", done.load(std::memory_order_relaxed), all.size()); });
  run.progress("split", all.size(), all.size());
  run.counters.rounded_evaluations += all.size();
  for (std::size_t k = 0; k < kernels.size(); ++k) {
    KernelCaseResult& kr = cr.kernels[k];
    for (std::uint64_t t : wrong[k]) {
      const std::size_t pos = static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), t) - all.begin());
      if (flips[pos]) ++kr.errors_input_rounding; else ++kr.errors_arithmetic;
    }
  }
}

}  // namespace

const std::vector<std::string>& paper_kernel_order() {
  static const std::vector<std::string> order = {"ns", "bm", "llc", "gjk", "liu", "zc", "zw"};
  return order;
}

std::vector<StudyKernel> study_kernels(const std::vector<std::string>& names) {
  std::vector<StudyKernel> ordered;
  for (const std::string& p : paper_kernel_order())
    for (const KernelInfo& k : kernel_catalog())
      if (k.double_fn && ascii_lower(k.name) == p) ordered.push_back({k.name, k.double_fn});
  for (const KernelInfo& k : kernel_catalog()) {
    if (!k.double_fn) continue;
    const bool paper = std::find(paper_kernel_order().begin(), paper_kernel_order().end(), ascii_lower(k.name)) !=
                       paper_kernel_order().end();
    if (!paper) ordered.push_back({k.name, k.double_fn});
  }
  if (names.empty()) return ordered;

  std::vector<std::string> wanted;
  for (const std::string& name : names) {
    const std::string l = ascii_lower(name);
    bool found = false;
    for (const StudyKernel& k : ordered) found = found || ascii_lower(k.name) == l;
    if (!found) {
      std::string known;
      for (const StudyKernel& k : ordered) known += (known.empty() ? "" : ", ") + k.name;
      const KernelInfo* info = nullptr;
      for (const KernelInfo& k : kernel_catalog())
        if (ascii_lower(k.name) == l) info = &k;
      if (info)
        throw std::invalid_argument("kernel '" + name + "' has no double build, the study cannot time it (kernels "
                                    "with one: " + known + ")");
      throw std::invalid_argument("unknown kernel '" + name + "' (kernels with a double build: " + known + ")");
    }
    wanted.push_back(l);
  }
  std::vector<StudyKernel> out;
  for (const StudyKernel& k : ordered)
    if (std::find(wanted.begin(), wanted.end(), ascii_lower(k.name)) != wanted.end()) out.push_back(k);
  return out;
}

const KernelCaseResult* CaseResult::kernel(std::string_view name) const {
  for (const KernelCaseResult& k : kernels)
    if (ascii_lower(k.kernel) == ascii_lower(name)) return &k;
  return nullptr;
}

const CaseResult* StudyResult::find_case(std::string_view object, const mpq_class& mu) const {
  for (const CaseResult& c : cases)
    if (c.object == object && c.mu == mu) return &c;
  return nullptr;
}

std::vector<mpq_class> StudyResult::mus() const {
  std::vector<mpq_class> out;
  for (const CaseResult& c : cases)
    if (std::find(out.begin(), out.end(), c.mu) == out.end()) out.push_back(c.mu);
  return out;
}

std::vector<std::string> StudyResult::objects() const {
  std::vector<std::string> out;
  for (const CaseResult& c : cases)
    if (std::find(out.begin(), out.end(), c.object) == out.end()) out.push_back(c.object);
  return out;
}

std::vector<ContactSet> study_contact_sets(const StudyOptions& options) {
  if (!options.contact_sets.empty()) return options.contact_sets;
  if (options.n < 3) throw std::invalid_argument("the study needs n >= 3 contacts per object");
  if (options.mus.empty()) throw std::invalid_argument("the study needs at least one friction coefficient");
  for (const mpq_class& mu : options.mus)
    if (mu <= 0) throw std::invalid_argument("friction coefficient " + mu.get_str() + " is not > 0");
  std::vector<const TestObject*> objects;
  if (options.objects.empty()) {
    for (const TestObject& o : test_objects()) objects.push_back(&o);
  } else {
    for (const std::string& name : options.objects) {
      const TestObject* o = find_test_object(name);
      if (!o) {
        std::string known;
        for (const TestObject& t : test_objects()) known += (known.empty() ? "" : ", ") + t.name;
        throw std::invalid_argument("unknown object '" + name + "' (known: " + known + ")");
      }
      objects.push_back(o);
    }
  }
  std::vector<ContactSet> sets;
  for (const TestObject* o : objects)
    for (const mpq_class& mu : options.mus)
      sets.push_back({o->name, mu, options.seed, sample_contacts(*o, options.n, options.seed, mu)});
  return sets;
}

StudyResult run_study(const StudyOptions& options, const StudyCallbacks& callbacks) {
  const auto t0 = Clock::now();
  const std::vector<StudyKernel> kernels = options.kernels.empty() ? study_kernels() : options.kernels;
  if (kernels.empty()) throw std::invalid_argument("no kernel to run");
  for (std::size_t a = 0; a < kernels.size(); ++a) {
    if (!kernels[a].fn) throw std::invalid_argument("kernel '" + kernels[a].name + "' has no function");
    for (std::size_t b = 0; b < a; ++b)
      if (ascii_lower(kernels[a].name) == ascii_lower(kernels[b].name))
        throw std::invalid_argument("kernel '" + kernels[a].name + "' listed twice");
  }
  const std::vector<ContactSet> sets = study_contact_sets(options);
  for (const ContactSet& s : sets)
    if (s.contacts.size() < 3) throw std::invalid_argument("contact set '" + s.object + "' has fewer than 3 contacts");

  StudyResult result;
  result.threads = resolve_thread_count(options.threads);
  result.n = options.contact_sets.empty() ? options.n : static_cast<int>(sets.front().contacts.size());
  result.seed = options.contact_sets.empty() ? options.seed : sets.front().seed;
  for (const StudyKernel& k : kernels) result.kernel_names.push_back(k.name);
  result.cases.reserve(sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s) {
    CaseResult cr;
    cr.object = sets[s].object;
    cr.mu = sets[s].mu;
    cr.seed = sets[s].seed;
    cr.contacts = sets[s].contacts;
    cr.n = static_cast<int>(cr.contacts.size());
    cr.contact_checksum = contact_checksum(cr.contacts);
    cr.triples = triple_count(cr.contacts.size());
    result.cases.push_back(std::move(cr));
    CaseRun run{options, callbacks, result.counters, result.threads, s, sets.size(), result.cases.back()};
    run_case(run, kernels, result);
    const CaseResult& done = result.cases.back();
    char line[256];
    if (done.cache_hit) {
      std::snprintf(line, sizeof line, "exact verdicts from the cache");
    } else {
      std::snprintf(line, sizeof line, "exact verdicts computed in %.2f s", done.exact_time_s);
    }
    std::string news = done.object + " mu=" + done.mu_text() + ": " + std::to_string(done.triples) + " triples, " +
                       std::to_string(done.exact_force_closure) + " force closure (" + line + ")";
    std::string erring;
    for (const KernelCaseResult& k : done.kernels)
      if (k.errors) erring += (erring.empty() ? "" : ", ") + k.kernel + " " + std::to_string(k.errors);
    news += "; errors: " + (erring.empty() ? std::string("none") : erring);
    log(callbacks, result, news, false);
  }
  result.wall_s = seconds_since(t0);
  return result;
}

}  // namespace fc
