// What the campaign engine (campaign.cpp, campaign_state.cpp,
// campaign_merge.cpp, fuzz_report.cpp) needs to know of one dimension's
// grasps, behind one small interface, so that a single engine serves planar
// and spatial campaigns: the families, the kernel catalogue, the build under
// test and the reference on a family's grasp, the finding lines and their
// shrinking, and the filtered builds' cost. The planar side is
// fuzz/planar_dimension.cpp, the spatial side fuzz/3d/spatial_dimension.cpp,
// the N-contact side fuzz/n/contact_dimension.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/campaign_state.hpp"
#include "fuzz/filter_cost.hpp"

namespace fc {

// One grasp through the build under test and the exact reference.
struct GraspOutcome {
  Verdict got = Verdict::Undecided;
  // The reference's verdict: Undecided only where the reference itself
  // prints `?` (spatial hull-exact); such a grasp is counted, never compared.
  Verdict exact = Verdict::Undecided;
  FilterStats filter;           // the build's, on this grasp (not its shrinking)
  bool input_rounding = false;  // double builds: the input rounded to doubles already has the other exact verdict
  // The fast reference (planar span, filtered) only: `exact` is span's alone
  // (span_decided), or hull-exact's after a recheck (rechecked), which found
  // span wrong (reference_wrong).
  bool span_decided = false, rechecked = false, reference_wrong = false;
  // Disagreements only: the grasp's line with its exact verdict (no newline),
  // its bits, and, if a simpler grasp still disagrees, the same of that one.
  std::string line, shrunk_line;
  std::size_t bits = 0, shrunk_bits = 0;
  Verdict shrunk_got = Verdict::Undecided;
};

// A campaign's build and reference bound to its families. test() is const
// and thread safe: the engine calls it from many threads at once.
class CampaignBuilds {
 public:
  virtual ~CampaignBuilds() = default;
  // Grasp `index` of the campaign's family `family` (an index into its
  // family list) for the campaign's seed.
  virtual GraspOutcome test(std::size_t family, std::uint64_t index) const = 0;
  // Grasps [first, first + count) of family `family`, into out[0, count),
  // and the build's filter counts over all of them (the outcomes' own
  // `filter` is then left empty: a batch counts its grasps together). The
  // counts and verdicts are test()'s, grasp by grasp; a dimension that can
  // decide a chunk of grasps in one batch overrides this loop over test().
  virtual FilterStats test_chunk(std::size_t family, std::uint64_t first, std::size_t count,
                                 GraspOutcome* out) const;
};

// n grasps of one family, for the report: each build runs on all of them.
class FamilySample {
 public:
  virtual ~FamilySample() = default;
  // The exact reference's verdict on grasp i; thread safe.
  virtual Verdict reference(std::size_t i) const = 0;
  // The build's verdict on grasp i and its filter counts; thread safe.
  virtual Verdict classify(const std::string& kernel, const PrecisionChoice& precision, std::size_t i,
                           FilterStats* filter) const = 0;
  // Filtered beside double for a kernel templated over the number type; nullopt for the others.
  virtual std::optional<FilterCost> filter_cost(const std::string& kernel) const = 0;
};

class CampaignDimension {
 public:
  virtual ~CampaignDimension() = default;
  virtual Dimension dimension() const = 0;
  virtual const char* adjective() const = 0;         // "planar", "spatial", "N-contact"
  virtual const char* grasps_extension() const = 0;  // ".grasps", ".grasps3"
  // A comma-separated list of families, "all" for every one, as each family's
  // canonical name (what the checkpoint and the summaries print).
  virtual std::optional<std::vector<std::string>> parse_families(std::string_view text, std::string* why) const = 0;
  virtual std::vector<std::string> all_families() const = 0;
  virtual const std::vector<KernelInfo>& kernels() const = 0;
  // Throws std::invalid_argument, as the dimension's registry does, for a
  // kernel it does not have, a precision the kernel refuses or bad options.
  virtual void check_build(const std::string& kernel, const PrecisionChoice& precision,
                           const CampaignOptions& options) const = 0;
  // True iff `line` (one line of a finding file) is a grasp line of this dimension.
  virtual bool is_grasp_line(std::string_view line) const = 0;
  virtual std::unique_ptr<CampaignBuilds> builds(const CampaignConfig& c) const = 0;
  virtual std::unique_ptr<FamilySample> sample(const std::string& family, std::uint64_t seed, std::size_t n,
                                               const CampaignOptions& options, const std::string& reference,
                                               int threads) const = 0;
};

const CampaignDimension& campaign_dimension(Dimension d);

// The three sides (fuzz/planar_dimension.cpp, fuzz/3d/spatial_dimension.cpp,
// fuzz/n/contact_dimension.cpp).
const CampaignDimension& planar_campaign_dimension();
const CampaignDimension& spatial_campaign_dimension();
const CampaignDimension& n_contact_campaign_dimension();

}  // namespace fc
