#include "fuzz/campaign.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "fuzz/campaign_dimension.hpp"
#include "fuzz/findings_file.hpp"
#include "support/durable_file.hpp"
#include "support/json_text.hpp"
#include "support/output_dir.hpp"
#include "support/parallel.hpp"

namespace fc {

namespace {

const PrecisionChoice kExact{PrecisionChoice::Kind::Exact};

// Grasps per batch: each batch ends with one append of its findings, and at
// most once a second with a checkpoint.
constexpr std::uint64_t kBatch = 1024;
constexpr double kCheckpointSeconds = 1.0;

bool exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

// Drops the findings past the checkpoint (found again on resume); the rest
// must be exactly the ones it counts.
void reconcile_findings(const CampaignState& s, const CampaignFiles& files) {
  const CampaignDimension& dim = campaign_dimension(s.config.dimension);
  for (const bool disagreements : {true, false}) {
    const std::string& path = disagreements ? files.disagreements : files.shrunk;
    std::vector<FindingLine> counted;
    for (FindingLine& f : read_findings(path, [&](std::string_view l) { return dim.is_grasp_line(l); })) {
      const std::size_t slot = family_slot(s.config, f.tag.family);
      if (slot < s.families.size() && f.tag.index < s.families[slot].cursor) counted.push_back(std::move(f));
    }
    write_finding_file(s, disagreements, counted, path, path + " (the campaign directory is damaged)");
  }
}

CampaignState start_or_resume(const CampaignConfig& config, const CampaignFiles& files, bool& resumed) {
  resumed = exists(files.checkpoint);
  if (!resumed) {
    for (const std::string* p : {&files.disagreements, &files.shrunk})
      if (exists(*p))
        throw std::runtime_error(*p + " exists but " + files.checkpoint +
                                 " does not: it is not this campaign's; choose an empty directory");
    CampaignState s = CampaignState::start(config);
    write_file_atomically(files.disagreements, findings_header(config, "disagreements"));
    write_file_atomically(files.shrunk, findings_header(config, "shrunk disagreements"));
    write_file_atomically(files.checkpoint, format_state(s));
    return s;
  }
  CampaignState s = load_checkpoint(files.checkpoint);
  const std::string diff = config.difference(s.config);
  if (!diff.empty())
    throw std::runtime_error(files.checkpoint + " is the checkpoint of another campaign (" + diff +
                             "); use another output directory, or delete it to start over");
  reconcile_findings(s, files);
  return s;
}

double rate(std::uint64_t part, std::uint64_t whole) {
  return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
}

// A tally's fields, after those `fields` already holds (the family's name).
Json tally_json(const FamilyTally& t, Json fields = Json::object()) {
  fields["tested"] = t.tested;
  fields["disagreements"] = t.disagreements;
  fields["rate"] = rate(t.disagreements, t.tested);
  fields["false_force_closure"] = t.false_force_closure;
  fields["missed_force_closure"] = t.missed_force_closure;
  fields["undecided"] = t.undecided;
  fields["input_rounding"] = t.input_rounding;
  fields["reference_undecided"] = t.reference_undecided;
  fields["exact_force_closure"] = t.exact_force_closure;
  fields["filter_evaluations"] = t.filter.evaluations;
  fields["filter_fallbacks"] = t.filter.fallbacks;
  fields["fallback_rate"] = rate(t.filter.fallbacks, t.filter.evaluations);
  fields["shrunk"] = t.shrunk;
  return fields;
}

// The fast reference's counts (after tally_json's), for campaigns that have one.
Json with_reference_counts(const CampaignConfig& c, const FamilyTally& t, Json fields) {
  if (!c.fast_reference()) return fields;
  fields["span_decided"] = t.span_decided;
  fields["hull_exact_rechecks"] = t.rechecks;
  fields["recheck_span_wrong"] = t.recheck_wrong;
  return fields;
}

// How the summaries and finding files name the reference.
std::string reference_phrase(const CampaignConfig& c) {
  if (!c.fast_reference()) return c.reference + " (exact)";
  return c.reference + " (filtered, certified; " + kRecheckReference + " rechecks every disagreement and 1 in " +
         std::to_string(c.recheck_share) + " grasps)";
}

}  // namespace

FilterStats CampaignBuilds::test_chunk(std::size_t family, std::uint64_t first, std::size_t count,
                                       GraspOutcome* out) const {
  FilterStats sum;
  for (std::size_t i = 0; i < count; ++i) {
    out[i] = test(family, first + i);
    sum.evaluations += out[i].filter.evaluations;
    sum.fallbacks += out[i].filter.fallbacks;
    for (int k = 0; k < kFilterStages; ++k) sum.decided[k] += out[i].filter.decided[k];
    out[i].filter = FilterStats{};
  }
  return sum;
}

CampaignFiles CampaignFiles::in(const std::string& dir, const std::string& checkpoint, Dimension dimension) {
  const std::filesystem::path d(dir);
  const std::string extension = campaign_dimension(dimension).grasps_extension();
  CampaignFiles f;
  f.dir = dir;
  f.checkpoint = checkpoint.empty() ? (d / "checkpoint").string() : checkpoint;
  f.disagreements = (d / ("disagreements" + extension)).string();
  f.shrunk = (d / ("shrunk" + extension)).string();
  return f;
}

CampaignState load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " (is it a campaign directory?)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_state(text.str(), path);
}

std::size_t family_slot(const CampaignConfig& c, const std::string& family) {
  for (std::size_t i = 0; i < c.families.size(); ++i)
    if (c.families[i] == family) return i;
  return c.families.size();
}

void write_finding_file(const CampaignState& s, bool disagreements, const std::vector<FindingLine>& lines,
                        const std::string& path, const std::string& source) {
  std::vector<std::uint64_t> per_family(s.families.size() + 1, 0);  // the last: unknown families
  for (const FindingLine& l : lines) ++per_family[family_slot(s.config, l.tag.family)];
  for (std::size_t i = 0; i <= s.families.size(); ++i) {
    const std::uint64_t want =
        i == s.families.size() ? 0 : disagreements ? s.families[i].disagreements : s.families[i].shrunk;
    if (per_family[i] != want)
      throw std::runtime_error(source + ": " + std::to_string(per_family[i]) + " findings of family " +
                               (i == s.families.size() ? std::string("(not in the campaign)")
                                                       : s.config.families[i]) +
                               " where the checkpoint counts " + std::to_string(want));
  }
  std::string text = findings_header(s.config, disagreements ? "disagreements" : "shrunk disagreements");
  for (const FindingLine& l : lines) text += l.text + "\n";
  write_file_atomically(path, text);
}

std::string findings_header(const CampaignConfig& c, const char* what) {
  const std::string kind = c.dimension == Dimension::Spatial    ? "spatial "
                           : c.dimension == Dimension::Contacts ? "N-contact (N " + c.options.contacts_name() + ") "
                                                                : "";
  return "# fcstudy fuzz " + kind + std::string(what) + ": kernel " + c.kernel + ", precision " + c.precision.name() +
         ", against " + reference_phrase(c) + "; seed " + std::to_string(c.seed) + ", n " + std::to_string(c.n) +
         " per family; the last token is the exact verdict\n";
}

CampaignRun run_campaign(const CampaignConfig& config, const CampaignFiles& files,
                         const std::function<void(const CampaignProgress&)>& progress) {
  // Refuse a bad kernel, precision or reference before touching any file.
  const CampaignDimension& dim = campaign_dimension(config.dimension);
  dim.check_build(config.kernel, config.precision, config.options);
  dim.check_build(config.reference, config.reference_precision(), config.options);
  if (config.fast_reference()) dim.check_build(kRecheckReference, kExact, config.options);
  if (config.families.empty()) throw std::invalid_argument("a campaign needs at least one family");
  const std::unique_ptr<CampaignBuilds> builds = dim.builds(config);

  const OutputDir campaign_dir(files.dir);  // made now: a directory that cannot be is an error before any work
  CampaignRun run;
  run.state = start_or_resume(config, files, run.resumed);
  CampaignState& s = run.state;
  run.already_tested = s.total().tested;
  const auto [lo, hi] = shard_range(config.n, config.shard);
  const int threads = resolve_thread_count(config.threads);

  using Clock = std::chrono::steady_clock;
  const double seconds_before = s.seconds;
  const auto began = Clock::now();
  auto last_checkpoint = began;
  auto checkpoint = [&] {
    s.seconds = seconds_before + std::chrono::duration<double>(Clock::now() - began).count();
    write_file_atomically(files.checkpoint, format_state(s));
    last_checkpoint = Clock::now();
  };

  for (std::size_t slot = 0; slot < config.families.size(); ++slot) {
    const std::string& family = config.families[slot];
    FamilyTally& t = s.families[slot];
    while (t.cursor < hi) {
      const std::uint64_t first = t.cursor, count = std::min(kBatch, hi - t.cursor);
      std::vector<GraspOutcome> outcomes(count);
      // Each item is a chunk of grasps one thread generates and decides.
      const std::uint64_t chunk = std::max<std::uint64_t>(1, config.chunk);
      const std::size_t chunks = static_cast<std::size_t>((count + chunk - 1) / chunk);
      std::vector<FilterStats> chunk_filter(chunks);
      parallel_sum(chunks, threads, [&](std::size_t item) -> std::uint64_t {
        const std::uint64_t begin = item * chunk, size = std::min(chunk, count - begin);
        chunk_filter[item] = builds->test_chunk(slot, first + begin, static_cast<std::size_t>(size),
                                                outcomes.data() + begin);
        return 0;
      });
      std::string found, shrunk;
      FamilyTally batch;
      for (const FilterStats& f : chunk_filter) {
        batch.filter.evaluations += f.evaluations;
        batch.filter.fallbacks += f.fallbacks;
      }
      for (std::uint64_t i = 0; i < count; ++i) {
        const GraspOutcome& o = outcomes[i];
        batch.span_decided += o.span_decided;
        batch.rechecks += o.rechecked;
        batch.recheck_wrong += o.reference_wrong;
        if (!batch.count(o.got, o.exact, FilterStats{})) continue;  // o.line is set exactly for these
        batch.input_rounding += o.input_rounding;
        const char* cause = config.precision.kind != PrecisionChoice::Kind::Double ? ""
                            : o.input_rounding                                    ? "cause=input-rounding"
                                                                                  : "cause=arithmetic";
        found += format_finding(o.line, {"found", family, first + i, o.got, cause});
        if (!o.shrunk_line.empty()) {
          ++batch.shrunk;
          const std::string sizes = "bits=" + std::to_string(o.bits) + "->" + std::to_string(o.shrunk_bits);
          shrunk += format_finding(o.shrunk_line, {"shrunk", family, first + i, o.shrunk_got, sizes});
        }
      }
      if (!found.empty()) append_durably(files.disagreements, found);
      if (!shrunk.empty()) append_durably(files.shrunk, shrunk);
      batch.cursor = count;
      t += batch;
      if (progress) progress({family, t.cursor - lo, hi - lo, t.disagreements});
      if (t.cursor == hi || std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= kCheckpointSeconds)
        checkpoint();
    }
    if (progress) progress({family, t.cursor - lo, hi - lo, t.disagreements});
  }
  checkpoint();
  write_summaries(s, files);
  return run;
}

void write_summary_json(std::ostream& out, const CampaignState& s) {
  const CampaignConfig& c = s.config;
  const auto [lo, hi] = shard_range(c.n, c.shard);
  // An N-contact campaign's dimension is "n" (its grasps are planar), the others' 2 or 3.
  const Json dimension = c.dimension == Dimension::Contacts ? Json(dimension_name(c.dimension))
                                                            : Json(dimension_number(c.dimension));
  Json campaign = {{"dimension", dimension},
                   {"kernel", c.kernel},
                   {"precision", c.precision.name()},
                   {"reference", c.reference},
                   {"seed", c.seed},
                   {"n", c.n},
                   {"shard", c.shard.name()},
                   {"indices", {lo, hi}},
                   {"complete", s.complete()}};
  if (c.dimension == Dimension::Spatial) campaign["facets"] = c.options.facets;
  if (c.fast_reference()) {
    campaign["reference_precision"] = c.reference_precision().name();
    campaign["recheck_reference"] = kRecheckReference;
    campaign["recheck_share"] = c.recheck_share;
  }
  if (c.dimension == Dimension::Contacts)
    campaign["contacts"] = {c.options.min_contacts, c.options.max_contacts};
  Json families = Json::array();
  for (std::size_t i = 0; i < s.families.size(); ++i)
    families.push_back(with_reference_counts(c, s.families[i], tally_json(s.families[i], {{"family", c.families[i]}})));
  out << json_text({{"campaign", std::move(campaign)},
                    {"families", std::move(families)},
                    {"total", with_reference_counts(c, s.total(), tally_json(s.total()))},
                    {"seconds", s.seconds}});
}

void write_summary_text(std::ostream& out, const CampaignState& s) {
  const CampaignConfig& c = s.config;
  const bool spatial = c.dimension == Dimension::Spatial;
  const std::string kind = spatial                                ? " (spatial)"
                           : c.dimension == Dimension::Contacts ? " (N contacts, " + c.options.contacts_name() + ")"
                                                                : "";
  out << "fuzz campaign" << kind << ": " << c.kernel << " " << c.precision.name()
      << " against " << reference_phrase(c) << ", seed " << c.seed << ", " << c.n
      << " grasps per family, shard " << c.shard.name() << (s.complete() ? "" : " (incomplete)") << "\n\n";
  int width = 11;  // the family column: spatial names ("axis-in-plane/polyhedral") are longer
  for (const std::string& f : c.families) width = std::max(width, static_cast<int>(f.size()));
  char line[320];
  std::snprintf(line, sizeof line, "%-*s %9s %9s %9s %7s %7s %9s %8s %9s %7s%s\n", width, "family", "tested",
                "disagree", "rate", "false1", "false0", "undecided", "rounding", "fallback", "shrunk",
                spatial ? "    ref?" : "");
  out << line;
  auto row = [&](const std::string& name, const FamilyTally& t) {
    const double r = t.tested ? 100.0 * static_cast<double>(t.disagreements) / static_cast<double>(t.tested) : 0;
    const double fb = t.filter.evaluations ? 100.0 * static_cast<double>(t.filter.fallbacks) /
                                                 static_cast<double>(t.filter.evaluations)
                                           : 0;
    char ref[32] = "";
    if (spatial) std::snprintf(ref, sizeof ref, " %7llu", static_cast<unsigned long long>(t.reference_undecided));
    std::snprintf(line, sizeof line, "%-*s %9llu %9llu %8.3f%% %7llu %7llu %9llu %8llu %8.2f%% %7llu%s\n", width,
                  name.c_str(), static_cast<unsigned long long>(t.tested),
                  static_cast<unsigned long long>(t.disagreements), r,
                  static_cast<unsigned long long>(t.false_force_closure),
                  static_cast<unsigned long long>(t.missed_force_closure),
                  static_cast<unsigned long long>(t.undecided), static_cast<unsigned long long>(t.input_rounding), fb,
                  static_cast<unsigned long long>(t.shrunk), ref);
    out << line;
  };
  for (std::size_t i = 0; i < s.families.size(); ++i) row(c.families[i], s.families[i]);
  row("total", s.total());
  out << "\nfalse1 = said force closure, exact says not; false0 = the reverse; rounding = (double\n"
         "builds) disagreements already in the exact verdict of the input rounded to doubles, the rest\n"
         "being the arithmetic's; fallback = filtered evaluations that needed exact arithmetic;\n"
         "shrunk = disagreements with a simpler grasp found.\n";
  if (spatial)
    out << "ref? = grasps the reference itself left undecided ('?'): tested, never compared.\n";
  if (c.fast_reference()) {
    const FamilyTally t = s.total();
    std::snprintf(line, sizeof line,
                  "\nreference verdicts: %llu decided by %s (filtered), %llu rechecked by %s, of which %llu\n"
                  "found %s wrong%s\n",
                  static_cast<unsigned long long>(t.span_decided), c.reference.c_str(),
                  static_cast<unsigned long long>(t.rechecks), kRecheckReference,
                  static_cast<unsigned long long>(t.recheck_wrong), c.reference.c_str(),
                  t.recheck_wrong == 0 ? "" : " (A WRONG REFERENCE: report it)");
    out << line;
  }
  std::snprintf(line, sizeof line, "%.1f s of work\n", s.seconds);
  out << line;
}

void write_summaries(const CampaignState& s, const CampaignFiles& files) {
  std::ostringstream json, text;
  write_summary_json(json, s);
  write_summary_text(text, s);
  OutputDir out(files.dir);
  out.write("summary.json", json.str());
  out.write("summary.txt", text.str());
}

}  // namespace fc
