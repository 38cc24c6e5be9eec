// What a fuzz campaign is (its configuration) and how far it has come (its
// tallies), and the checkpoint file that holds both. The checkpoint is the
// campaign's only state: a run killed at any moment resumes from it, and
// shards run on separate machines are merged from theirs.
//
//   fcstudy fuzz state v1
//   dimension 3                 spatial (3) and N-contact (n) campaigns only (none: planar)
//   kernel ns
//   precision double
//   reference hull-exact
//   recheck_share 1000          the fast reference (span) only
//   zc_epsilon 9.9999999999999995e-07
//   facets 16                   spatial campaigns only
//   contacts 3,64               N-contact campaigns only: the range of N
//   seed 1
//   n 10000
//   shard 0/1
//   shrink_budget 400
//   families infinity,collinear
//   family infinity cursor 10000 tested 10000 disagreements 12 ...
//   family collinear cursor 2048 tested 2048 disagreements 3 ...
//   seconds 12.5
//   end
//
// A spatial family line ends in `reference_undecided N`; with the fast
// reference a family line ends in `span_decided N rechecks N recheck_wrong N`. A family's cursor
// is the next index to test; the shard tests indices
// [lo, hi) of every family (shard_range), so the family is done when the
// cursor reaches hi.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzz/dimension.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/registry.hpp"

namespace fc {

struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
  std::string name() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Parses "i/n" with 0 <= i < n <= 1000000.
std::optional<Shard> parse_shard(std::string_view text, std::string* why);

// The indices [lo, hi) of each family that shard i of n tests: contiguous
// ranges that partition [0, n) exactly.
std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t n, const Shard& shard);

// The kernel options of a campaign or a report; each dimension reads its own.
struct CampaignOptions {
  double zc_epsilon = 1e-6;  // zc's termination tolerance (planar and spatial)
  int facets = 16;           // spatial peers only: a circular cone's inscribed pyramid (kDefaultPyramidFacets)
  // N-contact campaigns only: each grasp's N is drawn from [min_contacts,
  // max_contacts] (n_family_grasp's defaults), 1 <= min <= max <= kMaxContactsN.
  std::size_t min_contacts = 3, max_contacts = 64;
  std::string contacts_name() const { return std::to_string(min_contacts) + "," + std::to_string(max_contacts); }
};

// The planar reference that runs at precision filtered (its filter is
// certified) and has its verdicts rechecked by hull-exact: on every
// disagreement and on a seeded sample (CampaignConfig::recheck_share).
constexpr const char* kFastReference = "span";
constexpr const char* kRecheckReference = "hull-exact";

struct CampaignConfig {
  Dimension dimension = Dimension::Planar;
  std::string kernel = "ns";
  PrecisionChoice precision;
  std::string reference = "hull-exact";  // run at precision exact, the fast reference at filtered
  // The fast reference only: one grasp in recheck_share (seeded, not every
  // recheck_share-th) is rechecked by hull-exact besides the disagreements;
  // 0 rechecks the disagreements only.
  std::uint64_t recheck_share = 1000;
  CampaignOptions options;
  // Canonical family names of the dimension (CampaignDimension::parse_families).
  std::vector<std::string> families;
  std::uint64_t n = 10000;  // grasps per family, over all shards
  std::uint64_t seed = 1;
  Shard shard;
  int shrink_budget = 400;  // evaluations per disagreement; 0 = no shrinking
  int threads = 0;          // 0 = all cores; not part of the checkpoint (results do not depend on it)
  // Grasps a thread generates and decides by the build under test in one
  // batch call (kernels/batch/force_closure_batch.hpp) before the reference
  // sees them one by one; 0 decides one grasp at a time. Not part of the
  // checkpoint either: the verdicts and counts do not depend on it.
  std::size_t chunk = 64;

  bool fast_reference() const { return dimension == Dimension::Planar && reference == kFastReference; }
  PrecisionChoice reference_precision() const {
    return PrecisionChoice{fast_reference() ? PrecisionChoice::Kind::Filtered : PrecisionChoice::Kind::Exact};
  }
  // Whether grasp `index` of family slot `family` is in the seeded recheck sample.
  bool in_recheck_sample(std::size_t family, std::uint64_t index) const;

  // Empty if the two describe the same campaign (threads aside), else the
  // first difference, e.g. "seed 1 != 2".
  std::string difference(const CampaignConfig& other) const;
};

// A verdict disagrees with the exact one unless they are equal or the build
// could not decide (interval's '?').
inline bool disagrees(Verdict got, bool exact) { return got != Verdict::Undecided && got != verdict(exact); }

struct FamilyTally {
  std::uint64_t cursor = 0;  // next index to test
  std::uint64_t tested = 0;
  std::uint64_t disagreements = 0;
  std::uint64_t false_force_closure = 0;  // said 1, exact 0
  std::uint64_t missed_force_closure = 0;  // said 0, exact 1
  std::uint64_t undecided = 0;             // '?' (interval): never a disagreement
  // The reference's own '?' (spatial hull-exact where its pyramids never
  // close): such a grasp is tested but not compared; never a disagreement.
  std::uint64_t reference_undecided = 0;
  // double builds only: disagreements already in the exact verdict of the
  // input rounded to doubles (the rest are the arithmetic's)
  std::uint64_t input_rounding = 0;
  std::uint64_t exact_force_closure = 0;
  FilterStats filter;           // filtered builds only
  std::uint64_t shrunk = 0;     // disagreements a simpler grasp was found for
  // The fast reference only: grasps whose exact verdict span (filtered)
  // gave alone, grasps hull-exact rechecked (every disagreement, the seeded
  // sample; their verdict is hull-exact's), and rechecks where span's
  // verdict was not hull-exact's (a wrong reference: must stay 0).
  std::uint64_t span_decided = 0, rechecks = 0, recheck_wrong = 0;

  // Counts one tested grasp (the cursor aside): the build's verdict, the
  // exact one, and the filter's work on it. True if they disagree.
  bool count(Verdict got, bool exact, const FilterStats& grasp_filter);
  // The same with the reference's verdict, which may be Undecided.
  bool count(Verdict got, Verdict reference, const FilterStats& grasp_filter);
  FamilyTally& operator+=(const FamilyTally& o);
};

struct CampaignState {
  CampaignConfig config;
  std::vector<FamilyTally> families;  // parallel to config.families
  double seconds = 0;                 // work time over all runs (resumes add up)

  // A fresh state: every cursor at the shard's lo.
  static CampaignState start(const CampaignConfig& config);
  bool complete() const;
  FamilyTally total() const;
};

std::string format_state(const CampaignState& s);
// Throws std::runtime_error naming `name` and what is wrong.
CampaignState parse_state(const std::string& text, const std::string& name);

}  // namespace fc
