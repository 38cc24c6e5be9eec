#include "reports/3d/table5.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "corpus/rational_text.hpp"
#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/gjk6.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/lp6.hpp"
#include "kernels/3d/ns3.hpp"
#include "kernels/3d/qhull6.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/3d/zc6.hpp"
#include "kernels/3d/zw6.hpp"
#include "reports/3d/prepared_contacts3.hpp"
#include "reports/verdict_cache.hpp"
#include "support/parallel.hpp"

namespace fc {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kBlock = 2048;  // triples per parallel work item

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Runs verdict(t) for t < count in parallel blocks, storing 0/1 in `out`;
// returns the wall time.
template <class Verdict1>
double run_blocks(std::uint64_t count, int threads, std::vector<std::uint8_t>& out, Verdict1 verdict,
                  const std::function<void(std::uint64_t)>& tick) {
  out.assign(count, 0);
  std::atomic<std::uint64_t> done{0};
  const std::size_t blocks = static_cast<std::size_t>((count + kBlock - 1) / kBlock);
  const auto t0 = Clock::now();
  parallel_sum(
      blocks, threads,
      [&](std::size_t b) -> std::uint64_t {
        const std::uint64_t lo = b * kBlock, hi = std::min<std::uint64_t>(count, lo + kBlock);
        for (std::uint64_t t = lo; t < hi; ++t) out[t] = verdict(t);
        done += hi - lo;
        return 0;
      },
      [&] { tick(done.load(std::memory_order_relaxed)); });
  return seconds_since(t0);
}

// What the peers are given: per contact, the wrenches of its inscribed
// pyramid (torque about the origin), and the same pyramid as an exact
// polyhedral contact for the linearization split.
struct PeerInput {
  std::vector<std::vector<Wrench6d>> wrenches;
  std::vector<Contact3> exact_pyramid;
  PeerInput(const std::vector<Contact3>& contacts, int facets) {
    for (const Contact3& c : contacts) {
      const Vec3d p = to_vec3d(c.p);
      std::vector<Wrench6d> w;
      std::vector<Vec3Q> edges;
      for (const Vec3d& e : inscribed_pyramid_edges(to_vec3d(c.n), nearest_double(c.mu), facets)) {
        w.push_back(wrench6(p, e));
        edges.push_back({mpq_class(e[0]), mpq_class(e[1]), mpq_class(e[2])});
      }
      wrenches.push_back(std::move(w));
      exact_pyramid.push_back(Contact3::polyhedral({mpq_class(p[0]), mpq_class(p[1]), mpq_class(p[2])}, edges));
    }
  }
  void gather(const Triple3& t, std::vector<Wrench6d>& out) const {
    out.clear();
    for (std::uint32_t c : t) out.insert(out.end(), wrenches[c].begin(), wrenches[c].end());
  }
};

// A checksum of the exact contacts, mu and the triple list: the cache key.
std::uint64_t input_checksum(const std::vector<Contact3>& contacts, const std::vector<Triple3>& triples) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto add = [&h](const std::string& s) { h = fnv1a64(s.data(), s.size() + 1, h); };
  for (const Contact3& c : contacts) {
    for (const mpq_class& x : c.p) add(format_rational(x));
    for (const mpq_class& x : c.n) add(format_rational(x));
    add(format_rational(c.mu));
  }
  return fnv1a64(triples.data(), triples.size() * sizeof(Triple3), h);
}

Grasp3 grasp_of(const std::vector<Contact3>& c, const Triple3& t) {
  Grasp3 g;
  g.contacts = {c[t[0]], c[t[1]], c[t[2]]};
  return g;
}

}  // namespace

const Method5* Table5Row::method(const std::string& name, const std::string& precision) const {
  for (const Method5& m : methods)
    if (m.name == name && m.precision == precision) return &m;
  return nullptr;
}

std::vector<Triple3> random_triples(std::size_t n, std::uint64_t count, std::uint64_t seed) {
  if (n < 3) throw std::invalid_argument("random triples need at least 3 contacts");
  std::mt19937_64 rng(seed);
  std::vector<Triple3> out;
  out.reserve(count);
  while (out.size() < count) {
    Triple3 t{static_cast<std::uint32_t>(rng() % n), static_cast<std::uint32_t>(rng() % n),
              static_cast<std::uint32_t>(rng() % n)};
    if (t[0] == t[1] || t[0] == t[2] || t[1] == t[2]) continue;
    std::sort(t.begin(), t.end());
    out.push_back(t);
  }
  return out;
}

Table5Row run_table5(const Object3Input& object, const mpq_class& mu, const Table5Options& o,
                     const Table5Progress& progress, const Table5Log& log) {
  const PreparedContacts3 pc(circular_contacts(object, mu));
  const std::vector<Triple3> triples = random_triples(pc.size(), o.triples, o.seed);
  const std::uint64_t T = triples.size();
  const int threads = resolve_thread_count(o.threads);
  const PeerInput peers(pc.exact, o.facets);
  Table5Row row;
  row.object = object.name;
  row.contacts = pc.size();
  row.triples = T;
  auto ticker = [&](const std::string& stage, std::uint64_t total) {
    if (progress) progress(stage, 0, total);
    return [&progress, stage, total](std::uint64_t done) {
      if (progress) progress(stage, done, total);
    };
  };
  auto view_of = [](const auto& views, const Triple3& t) {
    Grasp3View<typename std::decay_t<decltype(views[0].mu)>> g;
    for (int c = 0; c < 3; ++c) g.c[c] = views[t[c]];
    return g;
  };

  std::vector<std::vector<std::uint8_t>> verdicts;  // per method, in row.methods order
  auto add = [&](const std::string& name, const std::string& precision, std::uint64_t run_on, double secs) {
    Method5 m;
    m.name = name;
    m.precision = precision;
    m.run_on = run_on;
    m.subsampled = run_on < T;
    m.measured_s = secs;
    m.time_s = run_on ? secs * double(T) / double(run_on) : 0;
    row.methods.push_back(std::move(m));
  };

  // ns in double: the reduction and the planar test, on views made once.
  verdicts.emplace_back();
  add("ns", "double", T,
      run_blocks(T, threads, verdicts.back(),
                 [&](std::uint64_t t) { return Ns3Kernel{}(view_of(pc.as_double, triples[t])); },
                 ticker("ns double", T)));

  // The peers, each probed on the first triples to see whether it is slow.
  struct Peer {
    const char* name;
    std::function<bool(const std::vector<Wrench6d>&)> test;
  };
  const Peer peer_list[] = {
      {"gjk", [](const std::vector<Wrench6d>& w) { return gjk6_intersect(w).force_closure; }},
      {"zc", [](const std::vector<Wrench6d>& w) { return zc6_ray_shoot(w).force_closure; }},
      {"zw", [](const std::vector<Wrench6d>& w) { return zw6_q_distance(w.data(), w.size()).force_closure; }},
      {"qhull", [](const std::vector<Wrench6d>& w) { return qhull6_force_closure(w).force_closure; }},
      {"lp", [](const std::vector<Wrench6d>& w) { return lp6_force_closure(w).force_closure; }},
  };
  for (const Peer& p : peer_list) {
    auto one = [&](std::uint64_t t) {
      thread_local std::vector<Wrench6d> w;
      peers.gather(triples[t], w);
      return static_cast<std::uint8_t>(p.test(w));
    };
    // The probe: up to 512 triples or 50 ms, after one warm-up call.
    if (T) one(0);
    std::uint64_t probe = 0;
    const auto t0 = Clock::now();
    while (probe < std::min<std::uint64_t>(T, 512) && (probe < 4 || seconds_since(t0) < 0.05)) one(probe++);
    const double us = probe ? seconds_since(t0) * 1e6 / double(probe) : 0;
    std::uint64_t run_on = T;
    if (us > o.slow_us) run_on = std::min(T, std::string(p.name) == "qhull" ? o.qhull_subsample : o.slow_subsample);
    verdicts.emplace_back();
    add(p.name, "double", run_on, run_blocks(run_on, threads, verdicts.back(), one, ticker(p.name, run_on)));
  }

  // ns filtered: certified, so exact: the truth of every triple.
  verdicts.emplace_back();
  add("ns", "filtered", T,
      run_blocks(T, threads, verdicts.back(),
                 [&](std::uint64_t t) {
                   return Evaluate3<precision::Filtered>::run_prepared_lazy(
                              Ns3Kernel{}, view_of(pc.as_filter, triples[t]),
                              [&] { return grasp_of(pc.exact, triples[t]); }) == Verdict::ForceClosure;
                 },
                 ticker("ns filtered", T)));
  const std::vector<std::uint8_t>& exact = verdicts.back();
  for (std::uint8_t v : exact) row.exact_force_closure += v;

  // The cache: a valid file must agree with the fresh exact verdicts.
  if (!o.cache_dir.empty()) {
    VerdictKey key;
    key.reference = "ns-filtered";
    key.object = object.name;
    key.mu = mu.get_str();
    key.seed = o.seed;
    key.n = static_cast<int>(pc.size());
    key.triples = T;
    key.contacts = input_checksum(pc.exact, triples);
    const std::string path = (std::filesystem::path(o.cache_dir) / key.file_name()).string();
    std::vector<std::uint8_t> cached;
    const CacheLoad load = load_verdicts(path, key, cached);
    if (load.status == CacheLoadStatus::Loaded) {
      row.cache_hit = true;
      if (cached != exact)
        throw std::logic_error("exact verdicts of '" + object.name + "' differ from the valid cache file " + path +
                               ": the filtered ns is not deterministic, a bug");
    } else {
      if (load.status == CacheLoadStatus::Invalid && log) log("verdict cache: refusing " + path + ": " + load.reason);
      try {
        std::filesystem::create_directories(o.cache_dir);
        store_verdicts(path, key, exact);
      } catch (const std::exception& e) {
        if (log) log(std::string("verdict cache: not written: ") + e.what());
      }
    }
  }

  // Errors of each method against the truth.
  std::vector<std::uint64_t> disputed;  // triples some method gets wrong
  for (std::size_t m = 0; m + 1 < row.methods.size(); ++m) {
    Method5& r = row.methods[m];
    for (std::uint64_t t = 0; t < r.run_on; ++t) {
      r.force_closure += verdicts[m][t];
      if (verdicts[m][t] == exact[t]) continue;
      ++r.errors;
      (verdicts[m][t] ? r.false_force_closure : r.missed_force_closure)++;
      disputed.push_back(t);
    }
  }
  row.methods.back().force_closure = row.exact_force_closure;
  std::sort(disputed.begin(), disputed.end());
  disputed.erase(std::unique(disputed.begin(), disputed.end()), disputed.end());

  // The split: the exact verdict of what each kind of method was given.
  std::vector<std::uint8_t> pyramid(disputed.size()), rounded(disputed.size());
  std::vector<Contact3> rounded_contacts;
  for (const Contact3& c : pc.exact) {
    const Vec3d p = to_vec3d(c.p), n = to_vec3d(c.n);
    rounded_contacts.push_back(Contact3::circular({mpq_class(p[0]), mpq_class(p[1]), mpq_class(p[2])},
                                                  {mpq_class(n[0]), mpq_class(n[1]), mpq_class(n[2])},
                                                  mpq_class(nearest_double(c.mu))));
  }
  {
    std::vector<std::uint8_t> unused;
    run_blocks(disputed.size(), threads, unused,
               [&](std::uint64_t d) {
                 const Triple3& t = triples[disputed[d]];
                 pyramid[d] = hull_exact3d(grasp_of(peers.exact_pyramid, t)) == Verdict::ForceClosure;
                 rounded[d] = evaluate3<precision::Exact>(Ns3Kernel{}, grasp_of(rounded_contacts, t)) ==
                              Verdict::ForceClosure;
                 return 0;
               },
               ticker("error split", disputed.size()));
  }
  for (std::size_t m = 0; m + 1 < row.methods.size(); ++m) {
    Method5& r = row.methods[m];
    const bool is_ns = r.name == "ns";
    for (std::uint64_t t = 0; t < r.run_on; ++t) {
      if (verdicts[m][t] == exact[t]) continue;
      const std::size_t d = std::lower_bound(disputed.begin(), disputed.end(), t) - disputed.begin();
      const bool given = (is_ns ? rounded[d] : pyramid[d]) != exact[t];
      (given ? r.errors_given : r.errors_arithmetic)++;
      if (r.wrong.size() < o.wrong_examples) {
        r.wrong.push_back(triples[t]);
        r.wrong_given.push_back(given);
      }
    }
  }

  // The independent reference on a seeded sample and on every disputed triple.
  std::vector<std::uint64_t> check = disputed;
  const std::uint64_t sample = std::min(T, o.crosscheck);
  for (std::uint64_t s = 0; s < sample; ++s) check.push_back(s * T / sample);
  std::sort(check.begin(), check.end());
  check.erase(std::unique(check.begin(), check.end()), check.end());
  std::vector<std::uint8_t> outcome;  // 0 agrees, 1 contradicts, 2 undecided
  run_blocks(check.size(), threads, outcome,
             [&](std::uint64_t c) {
               const Verdict v = hull_exact3d(grasp_of(pc.exact, triples[check[c]]));
               if (v == Verdict::Undecided) return 2;
               return (v == Verdict::ForceClosure) != (exact[check[c]] != 0) ? 1 : 0;
             },
             ticker("hull-exact check", check.size()));
  row.reference_checked = check.size();
  for (std::size_t c = 0; c < check.size(); ++c) {
    row.reference_undecided += outcome[c] == 2;
    if (outcome[c] != 1) continue;
    ++row.reference_contradictions;
    if (row.contradictions.size() < 10) row.contradictions.push_back(triples[check[c]]);
  }
  return row;
}

}  // namespace fc
