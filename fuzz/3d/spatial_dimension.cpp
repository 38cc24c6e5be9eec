// The spatial side of the campaign engine (fuzz/campaign_dimension.hpp):
// .grasps3 lines (corpus/3d/grasps3_io.hpp), the 3D families
// (corpus/3d/degenerate_corpus3.hpp), the 3D registry (any kernel x
// precision of kernels/3d/registry3.hpp under test, hull-exact 3D the
// reference, whose `?` is counted and never compared), the 3D shrinker.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "corpus/3d/degenerate_corpus3.hpp"
#include "corpus/3d/grasps3_io.hpp"
#include "fuzz/3d/filter_cost3.hpp"
#include "fuzz/3d/shrink3.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/differential_test.hpp"
#include "kernels/3d/registry3.hpp"
#include "support/parallel.hpp"

namespace fc {

namespace {

static_assert(CampaignOptions{}.facets == kDefaultPyramidFacets, "a campaign's default pyramid is the peers' default");

const PrecisionChoice kExact{PrecisionChoice::Kind::Exact};

Kernel3Options spatial_options(const CampaignOptions& o) {
  Kernel3Options k;
  k.facets = o.facets;
  k.zc_epsilon = o.zc_epsilon;
  return k;
}

std::vector<FamilySpec3> specs_of(const std::vector<std::string>& names) {
  std::vector<FamilySpec3> out;
  for (const std::string& n : names) {
    std::string why;
    const std::optional<FamilySpec3> f = parse_family3(n, &why);
    if (!f) throw std::invalid_argument(why);
    out.push_back(*f);
  }
  return out;
}

// The grasp a double build sees: every number rounded to the nearest double
// and taken back exactly; nullopt if one leaves double's range.
std::optional<Grasp3> rounded_grasp3(const Grasp3& g) {
  Grasp3 r = g;
  bool finite = true;
  auto round = [&](mpq_class& q) {
    const double d = q.get_d();
    finite &= std::isfinite(d);
    if (finite) q = mpq_class(d);
  };
  for (Contact3& c : r.contacts) {
    for (mpq_class& x : c.p) round(x);
    for (mpq_class& x : c.n) round(x);
    round(c.mu);
    for (Vec3Q& e : c.edges)
      for (mpq_class& x : e) round(x);
  }
  if (!finite) return std::nullopt;
  return r;
}

struct SpatialOps {
  const std::string* reference;
  std::string line(const Grasp3& g) const {
    std::ostringstream out;
    write_grasp3_line(out, g);
    std::string text = out.str();
    if (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  }
  std::size_t size_bits(const Grasp3& g) const { return grasp3_size_bits(g); }
  // As error_cause does for planar grasps: the reference on the rounded
  // input. A rounded grasp it leaves undecided is put to the arithmetic.
  bool input_rounding(const Grasp3& g, bool exact) const {
    const std::optional<Grasp3> r = rounded_grasp3(g);
    if (!r) return true;  // a number beyond double's range: rounding it is the error
    const Verdict v = Classifier3(*reference, kExact).classify(*r);
    return v != Verdict::Undecided && (v == Verdict::ForceClosure) != exact;
  }
  ShrinkResult3 shrink(const Grasp3& g, const std::function<bool(const Grasp3&)>& still, int budget) const {
    return shrink_grasp3(g, still, budget);
  }
};

class SpatialBuilds final : public CampaignBuilds {
 public:
  explicit SpatialBuilds(const CampaignConfig& c) : c_(c), families_(specs_of(c.families)) {}
  GraspOutcome test(std::size_t family, std::uint64_t index) const override {
    const Kernel3Options options = spatial_options(c_.options);
    Classifier3 build(c_.kernel, c_.precision, options);
    Classifier3 reference(c_.reference, kExact, options);
    return differential_test(corpus_grasp3(families_[family], c_.seed, index), build, reference,
                             c_.precision.kind == PrecisionChoice::Kind::Double, c_.shrink_budget,
                             SpatialOps{&c_.reference});
  }

 private:
  CampaignConfig c_;
  std::vector<FamilySpec3> families_;
};

class SpatialSample final : public FamilySample {
 public:
  SpatialSample(const FamilySpec3& family, std::uint64_t seed, std::size_t n, const CampaignOptions& options,
                std::string reference, int threads)
      : grasps_(n), options_(spatial_options(options)), reference_(std::move(reference)) {
    parallel_sum(n, threads, [&](std::size_t i) -> std::uint64_t {
      grasps_[i] = corpus_grasp3(family, seed, i);
      return 0;
    });
  }
  Verdict reference(std::size_t i) const override {
    return Classifier3(reference_, kExact, options_).classify(grasps_[i]);
  }
  Verdict classify(const std::string& kernel, const PrecisionChoice& precision, std::size_t i,
                   FilterStats* filter) const override {
    Classifier3 build(kernel, precision, options_);
    const Verdict v = build.classify(grasps_[i]);
    if (filter) *filter = build.stats().filter;
    return v;
  }
  std::optional<FilterCost> filter_cost(const std::string& kernel) const override {
    for (const std::string& k : filter_cost3_kernels())
      if (k == kernel) return measure_filter_cost3(kernel, grasps_);
    return std::nullopt;
  }

 private:
  std::vector<Grasp3> grasps_;
  Kernel3Options options_;
  std::string reference_;
};

class SpatialDimension final : public CampaignDimension {
 public:
  Dimension dimension() const override { return Dimension::Spatial; }
  const char* adjective() const override { return "spatial"; }
  const char* grasps_extension() const override { return ".grasps3"; }
  std::optional<std::vector<std::string>> parse_families(std::string_view text, std::string* why) const override {
    const auto specs = parse_family3_list(text, why);
    if (!specs) return std::nullopt;
    std::vector<std::string> names;
    for (const FamilySpec3& f : *specs) names.push_back(f.name());
    return names;
  }
  std::vector<std::string> all_families() const override {
    std::vector<std::string> names;
    for (const FamilyInfo3& f : families3()) names.push_back(f.name);
    return names;
  }
  const std::vector<KernelInfo>& kernels() const override { return kernel3_catalog(); }
  void check_build(const std::string& kernel, const PrecisionChoice& precision,
                   const CampaignOptions& options) const override {
    Classifier3(kernel, precision, spatial_options(options));
  }
  bool is_grasp_line(std::string_view line) const override { return parse_grasp3_line(line).has_value(); }
  std::unique_ptr<CampaignBuilds> builds(const CampaignConfig& c) const override {
    return std::make_unique<SpatialBuilds>(c);
  }
  std::unique_ptr<FamilySample> sample(const std::string& family, std::uint64_t seed, std::size_t n,
                                       const CampaignOptions& options, const std::string& reference,
                                       int threads) const override {
    return std::make_unique<SpatialSample>(specs_of({family})[0], seed, n, options, reference, threads);
  }
};

}  // namespace

const CampaignDimension& spatial_campaign_dimension() {
  static const SpatialDimension d;
  return d;
}

}  // namespace fc
