#include "reports/3d/table6.hpp"

#include <atomic>
#include <stdexcept>
#include <vector>

#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/evaluate_pair3.hpp"
#include "kernels/3d/ns3.hpp"
#include "kernels/3d/pair_pruning.hpp"
#include "reports/3d/prepared_contacts3.hpp"
#include "support/parallel.hpp"
#include "support/timing.hpp"
#include "support/triples.hpp"

namespace fc {

namespace {

// The kept pairs as a symmetric bit matrix, one row of 64-bit words per
// contact, so that the third contacts of a pair are the AND of two rows.
class PairBits {
 public:
  explicit PairBits(std::size_t n) : n_(n), words_((n + 63) / 64), bits_(n * words_, 0) {}
  void set(std::size_t i, std::size_t j) { bits_[i * words_ + j / 64] |= std::uint64_t(1) << (j % 64); }
  bool test(std::size_t i, std::size_t j) const { return (bits_[i * words_ + j / 64] >> (j % 64)) & 1u; }
  const std::uint64_t* row(std::size_t i) const { return bits_.data() + i * words_; }
  std::size_t words() const { return words_; }
  void symmetrize() {
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i + 1; j < n_; ++j)
        if (test(i, j)) set(j, i);
  }

 private:
  std::size_t n_, words_;
  std::vector<std::uint64_t> bits_;
};

struct Counters {
  std::atomic<std::uint64_t> kept{0}, candidates{0}, tested{0}, fallbacks{0}, done{0};
};

// The pruned run over views of type NT: keep(i, j) decides a pair (i < j),
// third(g, i, j, k) and test(g, i, j, k) a triple.
template <class NT, class Keep, class Third, class Test>
PrunedRun pruned_run(const std::vector<Contact3View<NT>>& views, int threads, int passes, Keep keep, Third third,
                     Test test, const std::function<void(std::uint64_t)>& tick) {
  const std::size_t n = views.size();
  PrunedRun out;
  const Timing t = best_of(passes, [&] {
    Counters c;
    PairBits bits(n);
    c.kept = parallel_sum(n, threads, [&](std::size_t i) -> std::uint64_t {
      std::uint64_t kept = 0;
      for (std::size_t j = i + 1; j < n; ++j)
        if (keep(i, j)) bits.set(i, j), ++kept;
      return kept;
    });
    bits.symmetrize();
    const std::uint64_t fc = parallel_sum(
        n, threads,
        [&](std::size_t i) -> std::uint64_t {
          std::uint64_t cand = 0, tested = 0, fc = 0;
          Grasp3View<NT> g;
          g.c[0] = views[i];
          const std::uint64_t* ri = bits.row(i);
          for (std::size_t j = i + 1; j < n; ++j) {
            if (!bits.test(i, j)) continue;
            g.c[1] = views[j];
            const std::uint64_t* rj = bits.row(j);
            for (std::size_t w = (j + 1) / 64; w < bits.words(); ++w) {
              std::uint64_t x = ri[w] & rj[w];
              if (w == (j + 1) / 64) x &= ~std::uint64_t(0) << ((j + 1) % 64);
              while (x) {
                const std::size_t k = w * 64 + static_cast<std::size_t>(__builtin_ctzll(x));
                x &= x - 1;
                ++cand;
                g.c[2] = views[k];
                if (!third(g, i, j, k)) continue;
                ++tested;
                fc += test(g, i, j, k);
              }
            }
          }
          c.candidates += cand;
          c.tested += tested;
          c.done += choose2(n - 1 - i);
          return fc;
        },
        [&] { tick(c.done.load(std::memory_order_relaxed)); });
    out.kept_pairs = c.kept;
    out.candidate_triples = c.candidates;
    out.tested_triples = c.tested;
    out.force_closure = fc;
    return fc;
  });
  out.time_s = t.best_seconds;
  return out;
}

template <class NT, class Test>
UnprunedRun unpruned_run(const std::vector<Contact3View<NT>>& views, int threads, int passes, Test test,
                         const std::function<void(std::uint64_t)>& tick) {
  const std::size_t n = views.size();
  UnprunedRun out;
  const Timing t = best_of(passes, [&] {
    std::atomic<std::uint64_t> done{0};
    out.force_closure = parallel_sum(
        n, threads,
        [&](std::size_t i) -> std::uint64_t {
          std::uint64_t fc = 0;
          Grasp3View<NT> g;
          g.c[0] = views[i];
          for (std::size_t j = i + 1; j < n; ++j) {
            g.c[1] = views[j];
            for (std::size_t k = j + 1; k < n; ++k) {
              g.c[2] = views[k];
              fc += test(g, i, j, k);
            }
          }
          done += choose2(n - 1 - i);
          return fc;
        },
        [&] { tick(done.load(std::memory_order_relaxed)); });
    return out.force_closure;
  });
  out.time_s = t.best_seconds;
  return out;
}

}  // namespace

Table6Row run_table6(const Object3Input& object, const mpq_class& mu, const Table6Options& options,
                     const Table6Progress& progress) {
  const PreparedContacts3 pc(circular_contacts(object, mu));
  const std::size_t n = pc.size();
  if (n < 3) throw std::invalid_argument("object '" + object.name + "' has fewer than 3 contacts");
  const int threads = resolve_thread_count(options.threads);
  const int passes = options.passes < 1 ? 1 : options.passes;
  Table6Row row;
  row.object = object.name;
  row.contacts = n;
  row.pairs = choose2(n);
  row.triples = choose3(n);
  auto ticker = [&](const std::string& stage) {
    if (progress) progress(stage, 0, row.triples);
    return [&progress, stage, total = row.triples](std::uint64_t done) {
      if (progress) progress(stage, done, total);
    };
  };
  std::atomic<std::uint64_t> fallbacks{0};

  // Double: every sign at face value.
  auto keep_double = [&](std::size_t i, std::size_t j) {
    return pair_kept(prune_pair(pc.as_double[i], pc.as_double[j]));
  };
  auto third_double = [](const Grasp3View<double>& g, std::size_t, std::size_t, std::size_t) {
    return ThirdConeCrossesPlane{}(g);
  };
  auto ns_double = [](const Grasp3View<double>& g, std::size_t, std::size_t, std::size_t) {
    return Ns3Kernel{}(g);
  };
  row.pruned_double = pruned_run(pc.as_double, threads, passes, keep_double, third_double, ns_double,
                                 ticker("pruned double"));
  row.unpruned_double = unpruned_run(pc.as_double, threads, passes, ns_double, ticker("unpruned double"));

  // Filtered: certified signs, exact reruns where they cannot decide.
  auto keep_filtered = [&](std::size_t i, std::size_t j) {
    FilterStats s;
    const PairCase c = EvaluatePair3<precision::Filtered>::run_prepared(pc.as_bounded[i], pc.as_bounded[j],
                                                                        pc.exact[i], pc.exact[j], &s);
    if (s.fallbacks) fallbacks += s.fallbacks;
    return pair_kept(c);
  };
  auto filtered = [&](const auto& kernel) {
    return [&pc, &fallbacks, kernel](const Grasp3View<SemiStaticDouble>& g, std::size_t i, std::size_t j,
                                     std::size_t k) {
      FilterStats s;
      const Verdict v = Evaluate3<precision::Filtered>::run_prepared_lazy(
          kernel, g, [&] { return pc.grasp(i, j, k); }, &s);
      if (s.fallbacks) fallbacks += s.fallbacks;
      return v == Verdict::ForceClosure;
    };
  };
  row.pruned_filtered = pruned_run(pc.as_filter, threads, passes, keep_filtered, filtered(ThirdConeCrossesPlane{}),
                                   filtered(Ns3Kernel{}), ticker("pruned filtered"));
  row.pruned_filtered.fallbacks = fallbacks.exchange(0);
  row.unpruned_filtered = unpruned_run(pc.as_filter, threads, passes, filtered(Ns3Kernel{}),
                                       ticker("unpruned filtered"));
  row.unpruned_filtered.fallbacks = fallbacks.exchange(0);

  if (row.pruned_filtered.force_closure != row.unpruned_filtered.force_closure)
    throw std::logic_error("pair pruning dropped force-closure triples on '" + object.name + "': " +
                           std::to_string(row.pruned_filtered.force_closure) + " with pruning, " +
                           std::to_string(row.unpruned_filtered.force_closure) +
                           " without (filtered, exact verdicts): a bug in kernels/3d/pair_pruning.hpp");
  return row;
}

}  // namespace fc
