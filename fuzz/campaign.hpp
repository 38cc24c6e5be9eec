// A differential fuzz campaign: grasps of the chosen families go through the
// build under test (kernel x precision) and through the exact reference; the
// disagreements are counted per family, saved as they are found, and shrunk.
//
// A campaign is planar or spatial (CampaignConfig::dimension); one engine
// runs both, the dimension's grasps behind fuzz/campaign_dimension.hpp.
//
// The campaign lives in one directory:
//   checkpoint            the state (fuzz/campaign_state.hpp), replaced atomically
//   disagreements.grasps  every disagreement, with its exact verdict
//                         (disagreements.grasps3 for a spatial campaign)
//   shrunk.grasps         for each one a simpler grasp that still disagrees
//                         (shrunk.grasps3)
//   summary.json          counts and rates per family (for scripts)
//   summary.txt           the same as a table (for people)
//
// Safe to kill at any moment. The order of writes makes it so: a batch's
// findings are appended and fsynced before the checkpoint that counts them
// is renamed into place; on resume, findings past the checkpoint (from a
// batch the checkpoint does not count) are dropped, since the resumed run
// finds them again, and those before it must match its counts exactly.
// Results do not depend on the thread count or on where a run was stopped.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "fuzz/campaign_state.hpp"
#include "fuzz/findings_file.hpp"

namespace fc {

struct CampaignFiles {
  std::string dir;  // the campaign directory: the summaries go here (write_summaries)
  std::string checkpoint, disagreements, shrunk;
  // The files in `dir` of a campaign of dimension d; a non-empty
  // `checkpoint` overrides where the state goes.
  static CampaignFiles in(const std::string& dir, const std::string& checkpoint = "",
                          Dimension d = Dimension::Planar);
};

struct CampaignProgress {
  const std::string& family;  // its canonical name
  std::uint64_t done, total;  // of this family, in this shard
  std::uint64_t disagreements;
};

struct CampaignRun {
  CampaignState state;
  bool resumed = false;
  std::uint64_t already_tested = 0;  // grasps the checkpoint had counted when this run began
};

// Runs (or resumes) the campaign to completion and writes the summaries.
// Throws std::invalid_argument for a configuration the registry refuses and
// std::runtime_error for a checkpoint of another campaign, findings that do
// not match their checkpoint, or a file that cannot be written.
CampaignRun run_campaign(const CampaignConfig& config, const CampaignFiles& files,
                         const std::function<void(const CampaignProgress&)>& progress = {});

// The summaries of a state, as run_campaign and the merge write them:
// summary.json and summary.txt in files.dir (created if needed).
void write_summary_json(std::ostream& out, const CampaignState& s);
void write_summary_text(std::ostream& out, const CampaignState& s);
void write_summaries(const CampaignState& s, const CampaignFiles& files);

// The first line of both finding files: which build against which reference.
std::string findings_header(const CampaignConfig& c, const char* what);

// Reads and parses a checkpoint; throws std::runtime_error naming the file.
// (The checkpoint names the dimension: CampaignFiles::in(dir, "",
// load_checkpoint(...).config.dimension) then finds the finding files.)
CampaignState load_checkpoint(const std::string& path);

// The index of a family (by name) in c.families; c.families.size() if absent.
std::size_t family_slot(const CampaignConfig& c, const std::string& family);

// Writes the disagreements (or, if !disagreements, the shrunk) file of s from
// `lines`, which must be, in order, exactly the findings s counts per family;
// otherwise throws std::runtime_error, its message starting with `source`.
void write_finding_file(const CampaignState& s, bool disagreements, const std::vector<FindingLine>& lines,
                        const std::string& path, const std::string& source);

}  // namespace fc
