#include "fuzz/campaign_state.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "corpus/n/n_grasp.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "corpus/rational_text.hpp"
#include "predicates/number_types.hpp"
#include "support/integer_text.hpp"

namespace fc {

namespace {

const char* const kMagic = "fcstudy fuzz state v1";

bool parse_u64(const std::string& s, std::uint64_t& v) {
  const std::optional<std::uint64_t> x = parse_integer<std::uint64_t>(s);
  if (x) v = *x;
  return x.has_value();
}

// A number the writer wrote with exact_double (%.17g): read as the exact
// decimal it states, then rounded to the nearest double, which is the double
// written (17 significant digits single out one double; rounding is to nearest).
bool parse_double(const std::string& s, double& v) {
  const std::optional<mpq_class> q = parse_rational(s);
  if (!q) return false;
  v = nearest_double(*q);
  return true;
}

std::string family_list(const std::vector<std::string>& families) {
  std::string s;
  for (const std::string& f : families) s += (s.empty() ? "" : ",") + f;
  return s;
}

std::string exact_double(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The tally's fields in file order; one table drives the writer and the reader.
struct TallyField {
  const char* name;
  std::uint64_t FamilyTally::*member;
};
const TallyField kTallyFields[] = {
    {"cursor", &FamilyTally::cursor},
    {"tested", &FamilyTally::tested},
    {"disagreements", &FamilyTally::disagreements},
    {"false_force_closure", &FamilyTally::false_force_closure},
    {"missed_force_closure", &FamilyTally::missed_force_closure},
    {"undecided", &FamilyTally::undecided},
    {"input_rounding", &FamilyTally::input_rounding},
    {"exact_force_closure", &FamilyTally::exact_force_closure},
    {"shrunk", &FamilyTally::shrunk},
};
// Written after the others, and only by a campaign with the fast reference,
// so that every other checkpoint reads as before.
const TallyField kFastReferenceFields[] = {
    {"span_decided", &FamilyTally::span_decided},
    {"rechecks", &FamilyTally::rechecks},
    {"recheck_wrong", &FamilyTally::recheck_wrong},
};

}  // namespace

std::optional<Shard> parse_shard(std::string_view text, std::string* why) {
  const std::size_t slash = text.find('/');
  Shard s;
  if (slash != std::string_view::npos && parse_u64(std::string(text.substr(0, slash)), s.index) &&
      parse_u64(std::string(text.substr(slash + 1)), s.count) && s.count >= 1 && s.count <= 1000000 &&
      s.index < s.count)
    return s;
  if (why) *why = "a shard is i/n with 0 <= i < n <= 1000000, got '" + std::string(text) + "'";
  return std::nullopt;
}

std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t n, const Shard& shard) {
  // n * i / count without overflow: n < 2^40 is enforced by the callers' limits.
  const auto at = [&](std::uint64_t i) {
    return static_cast<std::uint64_t>(static_cast<unsigned __int128>(n) * i / shard.count);
  };
  return {at(shard.index), at(shard.index + 1)};
}

bool CampaignConfig::in_recheck_sample(std::size_t family, std::uint64_t index) const {
  if (recheck_share == 0) return false;
  // splitmix64's finalizer of (seed, family, index): a sample that does not
  // follow the index's residues, the same for every thread count and shard.
  auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(mix(seed ^ 0x7265636865636bULL) ^ family) ^ index) % recheck_share == 0;
}

std::string CampaignConfig::difference(const CampaignConfig& o) const {
  auto diff = [](const char* what, const std::string& a, const std::string& b) {
    return a == b ? std::string() : std::string(what) + " " + a + " != " + b;
  };
  for (const std::string& d :
       {diff("dimension", dimension_name(dimension), dimension_name(o.dimension)),
        diff("kernel", kernel, o.kernel), diff("precision", precision.name(), o.precision.name()),
        diff("reference", reference, o.reference),
        diff("recheck_share", fast_reference() ? std::to_string(recheck_share) : "-",
             o.fast_reference() ? std::to_string(o.recheck_share) : "-"),
        diff("zc_epsilon", exact_double(options.zc_epsilon), exact_double(o.options.zc_epsilon)),
        diff("facets", std::to_string(options.facets), std::to_string(o.options.facets)),
        // Only an N-contact campaign records its range (the others ignore it).
        dimension == Dimension::Contacts ? diff("contacts", options.contacts_name(), o.options.contacts_name())
                                         : std::string(),
        diff("families", family_list(families), family_list(o.families)),
        diff("n", std::to_string(n), std::to_string(o.n)), diff("seed", std::to_string(seed), std::to_string(o.seed)),
        diff("shard", shard.name(), o.shard.name()),
        diff("shrink_budget", std::to_string(shrink_budget), std::to_string(o.shrink_budget))})
    if (!d.empty()) return d;
  return "";
}

bool FamilyTally::count(Verdict got, bool exact, const FilterStats& grasp_filter) {
  ++tested;
  exact_force_closure += exact;
  undecided += got == Verdict::Undecided;
  filter.evaluations += grasp_filter.evaluations;
  filter.fallbacks += grasp_filter.fallbacks;
  if (!disagrees(got, exact)) return false;
  ++disagreements;
  (exact ? missed_force_closure : false_force_closure) += 1;
  return true;
}

bool FamilyTally::count(Verdict got, Verdict reference, const FilterStats& grasp_filter) {
  if (reference != Verdict::Undecided) return count(got, reference == Verdict::ForceClosure, grasp_filter);
  ++tested;
  ++reference_undecided;
  undecided += got == Verdict::Undecided;
  filter.evaluations += grasp_filter.evaluations;
  filter.fallbacks += grasp_filter.fallbacks;
  return false;
}

FamilyTally& FamilyTally::operator+=(const FamilyTally& o) {
  for (const TallyField& f : kTallyFields) this->*f.member += o.*f.member;
  reference_undecided += o.reference_undecided;
  for (const TallyField& f : kFastReferenceFields) this->*f.member += o.*f.member;
  filter.evaluations += o.filter.evaluations;
  filter.fallbacks += o.filter.fallbacks;
  return *this;
}

CampaignState CampaignState::start(const CampaignConfig& config) {
  CampaignState s;
  s.config = config;
  s.families.resize(config.families.size());
  for (FamilyTally& t : s.families) t.cursor = shard_range(config.n, config.shard).first;
  return s;
}

bool CampaignState::complete() const {
  const std::uint64_t hi = shard_range(config.n, config.shard).second;
  for (const FamilyTally& t : families)
    if (t.cursor < hi) return false;
  return true;
}

FamilyTally CampaignState::total() const {
  FamilyTally sum;
  for (const FamilyTally& t : families) sum += t;
  sum.cursor = 0;  // meaningless over families
  return sum;
}

std::string format_state(const CampaignState& s) {
  const CampaignConfig& c = s.config;
  std::ostringstream out;
  const bool spatial = c.dimension == Dimension::Spatial;
  const bool contacts = c.dimension == Dimension::Contacts;
  out << kMagic << '\n';
  if (c.dimension != Dimension::Planar) out << "dimension " << dimension_name(c.dimension) << '\n';
  out << "kernel " << c.kernel << '\n'
      << "precision " << c.precision.name() << '\n'
      << "reference " << c.reference << '\n';
  if (c.fast_reference()) out << "recheck_share " << c.recheck_share << '\n';
  out << "zc_epsilon " << exact_double(c.options.zc_epsilon) << '\n';
  if (spatial) out << "facets " << c.options.facets << '\n';
  if (contacts) out << "contacts " << c.options.contacts_name() << '\n';
  out << "seed " << c.seed << '\n'
      << "n " << c.n << '\n'
      << "shard " << c.shard.name() << '\n'
      << "shrink_budget " << c.shrink_budget << '\n'
      << "families " << family_list(c.families) << '\n';
  for (std::size_t i = 0; i < s.families.size(); ++i) {
    const FamilyTally& t = s.families[i];
    out << "family " << c.families[i];
    for (const TallyField& f : kTallyFields) out << ' ' << f.name << ' ' << t.*f.member;
    out << " filter_evaluations " << t.filter.evaluations << " filter_fallbacks " << t.filter.fallbacks;
    if (spatial) out << " reference_undecided " << t.reference_undecided;
    if (c.fast_reference())
      for (const TallyField& f : kFastReferenceFields) out << ' ' << f.name << ' ' << t.*f.member;
    out << '\n';
  }
  out << "seconds " << exact_double(s.seconds) << '\n' << "end\n";
  return out.str();
}

CampaignState parse_state(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  auto fail = [&](const std::string& why) -> CampaignState {
    throw std::runtime_error(name + ":" + std::to_string(number) + ": " + why);
  };
  auto next = [&](const char* key) -> std::string {
    ++number;
    if (!std::getline(in, line)) fail(std::string("missing '") + key + "' line");
    const std::string prefix = std::string(key) + " ";
    if (line.compare(0, prefix.size(), prefix) != 0) fail(std::string("expected '") + key + " ...', got '" + line + "'");
    return line.substr(prefix.size());
  };
  ++number;
  if (!std::getline(in, line) || line != kMagic) fail(std::string("not a fuzz checkpoint (no '") + kMagic + "' line)");
  CampaignState s;
  CampaignConfig& c = s.config;
  std::string why;
  {  // "dimension N" (spatial) or, in a planar checkpoint, straight "kernel ..."
    const std::streampos at = in.tellg();
    std::string peek;
    if (std::getline(in, peek) && peek.compare(0, 10, "dimension ") == 0) {
      ++number;
      const std::optional<Dimension> d = parse_dimension(peek.substr(10));
      if (!d) fail("bad dimension '" + peek.substr(10) + "' (2, 3 or n)");
      c.dimension = *d;
    } else {
      in.clear();
      in.seekg(at);
    }
  }
  const bool spatial = c.dimension == Dimension::Spatial;
  c.kernel = next("kernel");
  const auto precision = parse_precision(next("precision"), &why);
  if (!precision) fail(why);
  c.precision = *precision;
  c.reference = next("reference");
  if (c.fast_reference() && !parse_u64(next("recheck_share"), c.recheck_share)) fail("bad recheck_share");
  {
    const std::string eps = next("zc_epsilon");
    if (!parse_double(eps, c.options.zc_epsilon)) fail("bad zc_epsilon '" + eps + "'");
  }
  if (spatial) {
    std::uint64_t facets = 0;
    if (!parse_u64(next("facets"), facets) || facets < 1 || facets > 1000000) fail("bad facets");
    c.options.facets = static_cast<int>(facets);
  }
  if (c.dimension == Dimension::Contacts) {
    const std::string range = next("contacts");
    const std::size_t comma = range.find(',');
    std::uint64_t lo = 0, hi = 0;
    if (comma == std::string::npos || !parse_u64(range.substr(0, comma), lo) ||
        !parse_u64(range.substr(comma + 1), hi) || lo < kMinContactsN || lo > hi || hi > kMaxContactsN)
      fail("bad contacts '" + range + "' (LO,HI with " + std::to_string(kMinContactsN) + " <= LO <= HI <= " +
           std::to_string(kMaxContactsN) + ")");
    c.options.min_contacts = lo;
    c.options.max_contacts = hi;
  }
  if (!parse_u64(next("seed"), c.seed)) fail("bad seed");
  if (!parse_u64(next("n"), c.n)) fail("bad n");
  const auto shard = parse_shard(next("shard"), &why);
  if (!shard) fail(why);
  c.shard = *shard;
  std::uint64_t budget = 0;
  if (!parse_u64(next("shrink_budget"), budget) || budget > 1000000) fail("bad shrink_budget");
  c.shrink_budget = static_cast<int>(budget);
  const auto families = campaign_dimension(c.dimension).parse_families(next("families"), &why);
  if (!families) fail(why);
  c.families = *families;
  for (const std::string& f : c.families) {
    std::istringstream fields(next("family"));
    std::string family, key;
    fields >> family;
    if (family != f) fail("expected family " + f + ", got '" + family + "'");
    FamilyTally t;
    for (const TallyField& field : kTallyFields) {
      std::string v;
      if (!(fields >> key >> v) || key != field.name || !parse_u64(v, t.*field.member))
        fail(std::string("bad or missing '") + field.name + "' in family " + family);
    }
    std::string ve, vf;
    if (!(fields >> key >> ve) || key != "filter_evaluations" || !parse_u64(ve, t.filter.evaluations) ||
        !(fields >> key >> vf) || key != "filter_fallbacks" || !parse_u64(vf, t.filter.fallbacks))
      fail("bad or missing filter counts in family " + family);
    std::string vr;
    if (spatial && (!(fields >> key >> vr) || key != "reference_undecided" || !parse_u64(vr, t.reference_undecided)))
      fail("bad or missing 'reference_undecided' in family " + family);
    if (c.fast_reference())
      for (const TallyField& field : kFastReferenceFields) {
        std::string v;
        if (!(fields >> key >> v) || key != field.name || !parse_u64(v, t.*field.member))
          fail(std::string("bad or missing '") + field.name + "' in family " + family);
      }
    const auto [lo, hi] = shard_range(c.n, c.shard);
    if (t.cursor < lo || t.cursor > hi || t.tested != t.cursor - lo || t.disagreements > t.tested)
      fail("inconsistent counts in family " + family);
    s.families.push_back(t);
  }
  {
    const std::string secs = next("seconds");
    if (!parse_double(secs, s.seconds)) fail("bad seconds '" + secs + "'");
  }
  ++number;
  if (!std::getline(in, line) || line != "end") fail("missing 'end' line (a truncated checkpoint)");
  return s;
}

}  // namespace fc
