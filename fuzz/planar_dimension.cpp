// The planar side of the campaign engine (fuzz/campaign_dimension.hpp):
// .grasps lines, the planar families (corpus/degenerate_corpus.hpp), the
// planar registry, error_cause for double builds, fuzz/shrink.hpp.
#include <atomic>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasps_io.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/differential_test.hpp"
#include "fuzz/shrink.hpp"
#include "kernels/batch/force_closure_batch.hpp"
#include "kernels/error_cause.hpp"
#include "support/parallel.hpp"

namespace fc {

namespace {

const PrecisionChoice kExact{PrecisionChoice::Kind::Exact};

KernelOptions planar_options(const CampaignOptions& o) {
  KernelOptions k;
  k.zc_epsilon = o.zc_epsilon;
  return k;
}

std::vector<FamilySpec> specs_of(const std::vector<std::string>& names) {
  std::vector<FamilySpec> out;
  for (const std::string& n : names) {
    std::string why;
    const std::optional<FamilySpec> f = parse_family(n, &why);
    if (!f) throw std::invalid_argument(why);
    out.push_back(*f);
  }
  return out;
}

struct PlanarOps {
  std::string line(const Grasp& g) const {
    std::ostringstream out;
    write_grasp_line(out, g);
    std::string text = out.str();
    if (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  }
  std::size_t size_bits(const Grasp& g) const { return grasp_size_bits(g); }
  bool input_rounding(const Grasp& g, bool exact) const {
    try {
      return error_cause(g, exact) == ErrorCause::InputRounding;
    } catch (const std::domain_error&) {  // a number beyond double's range: rounding it is the error
      return true;
    }
  }
  ShrinkResult shrink(const Grasp& g, const std::function<bool(const Grasp&)>& still, int budget) const {
    return shrink_grasp(g, still, budget);
  }
};

// The build under test as differential_test sees it: a classifier kept by
// the thread (its counters run on over many grasps), with the counters of
// this grasp only, and its last verdict (for the fast reference).
class GraspBuild {
 public:
  explicit GraspBuild(Classifier& c) : c_(c), before_(c.stats().filter) {}
  Verdict classify(const Grasp& g) {
    last_ = c_.classify(g);
    const FilterStats& now = c_.stats().filter;
    stats_.filter.evaluations = now.evaluations - before_.evaluations;
    stats_.filter.fallbacks = now.fallbacks - before_.fallbacks;
    for (int k = 0; k < kFilterStages; ++k) stats_.filter.decided[k] = now.decided[k] - before_.decided[k];
    return last_;
  }
  const ClassifyStats& stats() const { return stats_; }
  Verdict last() const { return last_; }

 private:
  Classifier& c_;
  FilterStats before_;
  ClassifyStats stats_;
  Verdict last_ = Verdict::Undecided;
};

// The build under test for a grasp of a chunk that one batch call decided:
// its verdict is the batch's; the shrinker's candidates after it go to the
// thread's classifier. Its counters are the batch's, for the whole chunk.
class DecidedBuild {
 public:
  DecidedBuild(Classifier& c, Verdict decided) : c_(c), last_(decided) {}
  Verdict classify(const Grasp& g) {
    if (!first_) return c_.classify(g);
    first_ = false;
    return last_;
  }
  ClassifyStats stats() const { return {}; }
  Verdict last() const { return last_; }

 private:
  Classifier& c_;
  Verdict last_;
  bool first_ = true;
};

// Classifiers are made once a thread and campaign, not once a grasp: making
// one looks its kernel up by name and binds the policy, which cost as much as
// a filtered build's verdict. A classifier's verdicts do not depend on what it
// classified before; only its counters do, and GraspBuild takes differences.
struct ThreadClassifiers {
  std::uint64_t campaign = 0;  // PlanarBuilds::id_ the classifiers were made for
  std::optional<Classifier> build, reference, span, hull;
};

// The fast reference: span at precision filtered (every sign certified),
// and hull-exact, independent of it, on the grasp under test when the build
// disagrees with span or the grasp is in the seeded sample; then hull-exact's
// verdict is the exact one, and a difference from span's is counted. The
// grasp under test is the first one classified (differential_test asks the
// build first, then the reference); the shrinker's candidates after it are
// span's alone.
template <class Build>
class FastReference {
 public:
  FastReference(Classifier& span, Classifier& hull, const Build& build, bool sampled)
      : span_(span), hull_(hull), build_(build), sampled_(sampled) {}
  Verdict classify(const Grasp& g) {
    const Verdict s = span_.classify(g);
    if (!first_) return s;
    first_ = false;
    const bool disagreement = disagrees(build_.last(), s == Verdict::ForceClosure);
    if (!disagreement && !sampled_) {
      span_decided = true;
      return s;
    }
    rechecked = true;
    const Verdict h = hull_.classify(g);
    reference_wrong = h != s;
    return h;
  }
  bool span_decided = false, rechecked = false, reference_wrong = false;

 private:
  Classifier& span_;
  Classifier& hull_;
  const Build& build_;
  bool sampled_;
  bool first_ = true;
};

class PlanarBuilds final : public CampaignBuilds {
 public:
  explicit PlanarBuilds(const CampaignConfig& c) : c_(c), families_(specs_of(c.families)), id_(++last_id_) {}
  GraspOutcome test(std::size_t family, std::uint64_t index) const override {
    ThreadClassifiers& k = classifiers();
    GraspBuild build(*k.build);
    return against_reference(k, build, corpus_grasp(families_[family], c_.seed, index), family, index);
  }

  // The chunk's grasps, then the build's verdicts on all of them in one
  // batch call, then the reference grasp by grasp. The batch takes no kernel
  // options, so a campaign with other options than the defaults (zc's
  // epsilon) decides one grasp at a time, as does chunk 0.
  FilterStats test_chunk(std::size_t family, std::uint64_t first, std::size_t count,
                         GraspOutcome* out) const override {
    if (c_.chunk == 0 || planar_options(c_.options).zc_epsilon != KernelOptions{}.zc_epsilon)
      return CampaignBuilds::test_chunk(family, first, count, out);
    ThreadClassifiers& k = classifiers();
    // Kept by the thread: generating into a grasp reuses its numbers' storage.
    thread_local std::vector<Grasp> grasps;
    if (grasps.size() < count) grasps.resize(count);
    for (std::size_t i = 0; i < count; ++i) corpus_grasp(families_[family], c_.seed, first + i, grasps[i]);
    std::vector<Verdict> verdicts(count);
    ClassifyStats stats;
    force_closure(Span<const Grasp>(grasps.data(), count), Span<Verdict>(verdicts), c_.kernel, c_.precision,
                  &stats);
    for (std::size_t i = 0; i < count; ++i) {
      DecidedBuild build(*k.build, verdicts[i]);
      out[i] = against_reference(k, build, grasps[i], family, first + i);
    }
    return stats.filter;
  }

 private:
  template <class Build>
  GraspOutcome against_reference(ThreadClassifiers& k, Build& build, const Grasp& g, std::size_t family,
                                 std::uint64_t index) const {
    const bool double_build = c_.precision.kind == PrecisionChoice::Kind::Double;
    if (!c_.fast_reference())
      return differential_test(g, build, *k.reference, double_build, c_.shrink_budget, PlanarOps{});
    FastReference<Build> reference(*k.span, *k.hull, build, c_.in_recheck_sample(family, index));
    GraspOutcome o = differential_test(g, build, reference, double_build, c_.shrink_budget, PlanarOps{});
    o.span_decided = reference.span_decided;
    o.rechecked = reference.rechecked;
    o.reference_wrong = reference.reference_wrong;
    return o;
  }

  ThreadClassifiers& classifiers() const {
    thread_local ThreadClassifiers k;
    if (k.campaign != id_) {
      k = ThreadClassifiers();
      k.build.emplace(c_.kernel, c_.precision, planar_options(c_.options));
      if (c_.fast_reference()) {
        k.span.emplace(kFastReference, c_.reference_precision());
        k.hull.emplace(kRecheckReference, kExact);
      } else {
        k.reference.emplace(c_.reference, kExact);
      }
      k.campaign = id_;
    }
    return k;
  }

  CampaignConfig c_;
  std::vector<FamilySpec> families_;
  std::uint64_t id_;  // distinct for every PlanarBuilds of the process
  static inline std::atomic<std::uint64_t> last_id_{0};
};

class PlanarSample final : public FamilySample {
 public:
  PlanarSample(const FamilySpec& family, std::uint64_t seed, std::size_t n, const CampaignOptions& options,
               std::string reference, int threads)
      : grasps_(n), options_(planar_options(options)), reference_(std::move(reference)) {
    parallel_sum(n, threads, [&](std::size_t i) -> std::uint64_t {
      grasps_[i] = corpus_grasp(family, seed, i);
      return 0;
    });
  }
  Verdict reference(std::size_t i) const override { return Classifier(reference_, kExact).classify(grasps_[i]); }
  Verdict classify(const std::string& kernel, const PrecisionChoice& precision, std::size_t i,
                   FilterStats* filter) const override {
    Classifier build(kernel, precision, options_);
    const Verdict v = build.classify(grasps_[i]);
    if (filter) *filter = build.stats().filter;
    return v;
  }
  std::optional<FilterCost> filter_cost(const std::string& kernel) const override {
    for (const std::string& k : filter_cost_kernels())
      if (k == kernel) return measure_filter_cost(kernel, grasps_);
    return std::nullopt;
  }

 private:
  std::vector<Grasp> grasps_;
  KernelOptions options_;
  std::string reference_;
};

class PlanarDimension final : public CampaignDimension {
 public:
  Dimension dimension() const override { return Dimension::Planar; }
  const char* adjective() const override { return "planar"; }
  const char* grasps_extension() const override { return ".grasps"; }
  std::optional<std::vector<std::string>> parse_families(std::string_view text, std::string* why) const override {
    const auto specs = parse_family_list(text, why);
    if (!specs) return std::nullopt;
    std::vector<std::string> names;
    for (const FamilySpec& f : *specs) names.push_back(f.name());
    return names;
  }
  std::vector<std::string> all_families() const override {
    std::vector<std::string> names;
    for (const FamilyInfo& f : corpus_families()) names.push_back(f.name);
    return names;
  }
  const std::vector<KernelInfo>& kernels() const override { return kernel_catalog(); }
  void check_build(const std::string& kernel, const PrecisionChoice& precision,
                   const CampaignOptions& options) const override {
    Classifier(kernel, precision, planar_options(options));
  }
  bool is_grasp_line(std::string_view line) const override { return parse_grasp_line(line).has_value(); }
  std::unique_ptr<CampaignBuilds> builds(const CampaignConfig& c) const override {
    return std::make_unique<PlanarBuilds>(c);
  }
  std::unique_ptr<FamilySample> sample(const std::string& family, std::uint64_t seed, std::size_t n,
                                       const CampaignOptions& options, const std::string& reference,
                                       int threads) const override {
    return std::make_unique<PlanarSample>(specs_of({family})[0], seed, n, options, reference, threads);
  }
};

}  // namespace

const CampaignDimension& planar_campaign_dimension() {
  static const PlanarDimension d;
  return d;
}

const CampaignDimension& campaign_dimension(Dimension d) {
  switch (d) {
    case Dimension::Spatial:
      return spatial_campaign_dimension();
    case Dimension::Contacts:
      return n_contact_campaign_dimension();
    case Dimension::Planar:
      break;
  }
  return planar_campaign_dimension();
}

}  // namespace fc
