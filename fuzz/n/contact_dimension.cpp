// The N-contact side of the campaign engine (fuzz/campaign_dimension.hpp):
// `n` lines of .grasps files (corpus/n/n_grasp_line.hpp), the N-contact
// families (corpus/n/n_families.hpp) with N drawn from the campaign's
// --contacts range, the N-contact catalogue (kernels/n/registry_n.hpp: any
// kernel x precision it has under test, hull-exact over all the wrenches the
// reference), the N-contact shrinker (fuzz/n/shrink_n.hpp).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "corpus/family_list.hpp"
#include "corpus/grasps_io.hpp"
#include "corpus/n/n_families.hpp"
#include "corpus/n/n_grasp_line.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/differential_test.hpp"
#include "fuzz/n/shrink_n.hpp"
#include "fuzz/prepared_cost.hpp"
#include "kernels/n/evaluate_n.hpp"
#include "kernels/n/ns_n.hpp"
#include "kernels/n/registry_n.hpp"
#include "support/parallel.hpp"

namespace fc {

namespace {

const PrecisionChoice kExact{PrecisionChoice::Kind::Exact};

// A family as parse_family_list_of wants it: named, comparable.
struct NFamilySpec {
  NFamily family;
  std::string name() const { return n_family_name(family); }
  bool operator==(const NFamilySpec& o) const { return family == o.family; }
};

std::optional<NFamilySpec> parse_one(std::string_view text, std::string* why) {
  const std::optional<NFamily> f = parse_n_family(text, why);
  if (!f) return std::nullopt;
  return NFamilySpec{*f};
}

std::vector<NFamily> families_of(const std::vector<std::string>& names) {
  std::vector<NFamily> out;
  for (const std::string& n : names) {
    std::string why;
    const std::optional<NFamily> f = parse_n_family(n, &why);
    if (!f) throw std::invalid_argument(why);
    out.push_back(*f);
  }
  return out;
}

void check_contacts(const CampaignOptions& o) {
  if (o.min_contacts < kMinContactsN || o.min_contacts > o.max_contacts || o.max_contacts > kMaxContactsN)
    throw std::invalid_argument("the contacts range " + o.contacts_name() + " is not LO,HI with " +
                                std::to_string(kMinContactsN) + " <= LO <= HI <= " + std::to_string(kMaxContactsN));
}

NGrasp family_grasp(NFamily f, std::uint64_t seed, std::uint64_t index, const CampaignOptions& o) {
  NGrasp g = n_family_grasp(f, seed, index, o.min_contacts, o.max_contacts);
  g.expected.reset();  // the campaign states the reference's verdict, never the family's
  return g;
}

// An N-contact kernel at one precision, as differential_test uses a
// Classifier: one thread, the stats summed over its calls.
class NBuild {
 public:
  NBuild(const std::string& kernel, const PrecisionChoice& precision) : run_(bind_n_kernel(kernel, precision)) {}
  Verdict classify(const NGrasp& g) { return run_(g, stats_); }
  const ClassifyStats& stats() const { return stats_; }

 private:
  NRunner run_;
  ClassifyStats stats_;
};

// The grasp a double build sees: every number rounded to the nearest double
// and taken back exactly; nullopt if one leaves double's range or a normal
// rounds to zero (the rounded input is then no grasp at all).
std::optional<NGrasp> rounded_n_grasp(const NGrasp& g) {
  NGrasp r = g;
  bool ok = true;
  auto round = [&](mpq_class& q) {
    const double d = q.get_d();
    ok &= std::isfinite(d);
    if (ok) q = mpq_class(d);
  };
  for (Contact& c : r.contacts) {
    for (mpq_class* x : {&c.x, &c.y, &c.nx, &c.ny, &c.mu}) round(*x);
    ok &= sgn(c.nx) != 0 || sgn(c.ny) != 0;
  }
  if (!ok) return std::nullopt;
  return r;
}

struct NOps {
  const std::string* reference;
  std::string line(const NGrasp& g) const {
    std::ostringstream out;
    write_n_grasp_line(out, g);
    std::string text = out.str();
    if (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  }
  std::size_t size_bits(const NGrasp& g) const { return n_grasp_size_bits(g); }
  // As error_cause does for three contacts: the reference on the rounded input.
  bool input_rounding(const NGrasp& g, bool exact) const {
    const std::optional<NGrasp> r = rounded_n_grasp(g);
    if (!r) return true;  // a number beyond double's range: rounding it is the error
    return (NBuild(*reference, kExact).classify(*r) == Verdict::ForceClosure) != exact;
  }
  ShrinkResultN shrink(const NGrasp& g, const std::function<bool(const NGrasp&)>& still, int budget) const {
    return shrink_n_grasp(g, still, budget);
  }
};

class NBuilds final : public CampaignBuilds {
 public:
  explicit NBuilds(const CampaignConfig& c) : c_(c), families_(families_of(c.families)) {}
  GraspOutcome test(std::size_t family, std::uint64_t index) const override {
    NBuild build(c_.kernel, c_.precision);
    NBuild reference(c_.reference, kExact);
    return differential_test(family_grasp(families_[family], c_.seed, index, c_.options), build, reference,
                             c_.precision.kind == PrecisionChoice::Kind::Double, c_.shrink_budget,
                             NOps{&c_.reference});
  }

 private:
  CampaignConfig c_;
  std::vector<NFamily> families_;
};

// ns-n is the one N-contact kernel templated over the number type: its
// filtered build beside its double build on prepared inputs.
FilterCost ns_n_filter_cost(const std::vector<NGrasp>& grasps) {
  using Filter = EvaluateN<precision::Filtered>;
  return measure_prepared_cost<Filter>(
      NsNKernel{}, grasps, [](const NGrasp& g) { return to_n_cone_grasp<double>(g); },
      [](const NGrasp& g) { return to_n_cone_grasp<Filter::filter_number<NsNKernel>>(g); });
}

class NSample final : public FamilySample {
 public:
  NSample(NFamily family, std::uint64_t seed, std::size_t n, const CampaignOptions& options, std::string reference,
          int threads)
      : grasps_(n), reference_(std::move(reference)) {
    parallel_sum(n, threads, [&](std::size_t i) -> std::uint64_t {
      grasps_[i] = family_grasp(family, seed, i, options);
      return 0;
    });
  }
  Verdict reference(std::size_t i) const override { return NBuild(reference_, kExact).classify(grasps_[i]); }
  Verdict classify(const std::string& kernel, const PrecisionChoice& precision, std::size_t i,
                   FilterStats* filter) const override {
    NBuild build(kernel, precision);
    const Verdict v = build.classify(grasps_[i]);
    if (filter) *filter = build.stats().filter;
    return v;
  }
  std::optional<FilterCost> filter_cost(const std::string& kernel) const override {
    if (kernel != "ns-n" || grasps_.empty()) return std::nullopt;
    return ns_n_filter_cost(grasps_);
  }

 private:
  std::vector<NGrasp> grasps_;
  std::string reference_;
};

class NContactDimension final : public CampaignDimension {
 public:
  Dimension dimension() const override { return Dimension::Contacts; }
  const char* adjective() const override { return "N-contact"; }
  const char* grasps_extension() const override { return ".grasps"; }
  std::optional<std::vector<std::string>> parse_families(std::string_view text, std::string* why) const override {
    std::vector<NFamilySpec> all;
    for (const NFamilyInfo& f : n_families()) all.push_back({f.family});
    const auto specs = parse_family_list_of(text, why, all, parse_one);
    if (!specs) return std::nullopt;
    std::vector<std::string> names;
    for (const NFamilySpec& f : *specs) names.push_back(f.name());
    return names;
  }
  std::vector<std::string> all_families() const override {
    std::vector<std::string> names;
    for (const NFamilyInfo& f : n_families()) names.push_back(f.name);
    return names;
  }
  const std::vector<KernelInfo>& kernels() const override { return n_kernel_catalog(); }
  void check_build(const std::string& kernel, const PrecisionChoice& precision,
                   const CampaignOptions& options) const override {
    bind_n_kernel(kernel, precision);
    check_contacts(options);
  }
  // An `n` line only: a three-contact line is no finding of this campaign.
  bool is_grasp_line(std::string_view line) const override {
    const std::optional<Grasp> g = parse_grasp_line(line);
    return g && g->many;
  }
  std::unique_ptr<CampaignBuilds> builds(const CampaignConfig& c) const override {
    return std::make_unique<NBuilds>(c);
  }
  std::unique_ptr<FamilySample> sample(const std::string& family, std::uint64_t seed, std::size_t n,
                                       const CampaignOptions& options, const std::string& reference,
                                       int threads) const override {
    check_contacts(options);
    return std::make_unique<NSample>(families_of({family})[0], seed, n, options, reference, threads);
  }
};

}  // namespace

const CampaignDimension& n_contact_campaign_dimension() {
  static const NContactDimension d;
  return d;
}

}  // namespace fc
