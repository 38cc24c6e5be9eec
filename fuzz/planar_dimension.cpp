// The planar side of the campaign engine (fuzz/campaign_dimension.hpp):
// .grasps lines, the planar families (corpus/degenerate_corpus.hpp), the
// planar registry, error_cause for double builds, fuzz/shrink.hpp.
#include <sstream>
#include <stdexcept>

#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasps_io.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/differential_test.hpp"
#include "fuzz/shrink.hpp"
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

class PlanarBuilds final : public CampaignBuilds {
 public:
  explicit PlanarBuilds(const CampaignConfig& c) : c_(c), families_(specs_of(c.families)) {}
  GraspOutcome test(std::size_t family, std::uint64_t index) const override {
    Classifier build(c_.kernel, c_.precision, planar_options(c_.options));
    Classifier reference(c_.reference, kExact);
    return differential_test(corpus_grasp(families_[family], c_.seed, index), build, reference,
                             c_.precision.kind == PrecisionChoice::Kind::Double, c_.shrink_budget, PlanarOps{});
  }

 private:
  CampaignConfig c_;
  std::vector<FamilySpec> families_;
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
