#include "fuzz/campaign_merge.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "support/durable_file.hpp"
#include "fuzz/campaign_dimension.hpp"
#include "fuzz/findings_file.hpp"

namespace fc {

CampaignState merge_campaigns(const std::vector<std::string>& shard_dirs, const CampaignFiles& out) {
  if (shard_dirs.empty()) throw std::runtime_error("nothing to merge: give the shards' directories");
  std::vector<CampaignState> shards;
  std::vector<CampaignFiles> files;
  for (const std::string& dir : shard_dirs) {  // the checkpoint says the dimension, which names the finding files
    shards.push_back(load_checkpoint(CampaignFiles::in(dir).checkpoint));
    files.push_back(CampaignFiles::in(dir, "", shards.back().config.dimension));
  }
  const CampaignDimension& dim = campaign_dimension(shards[0].config.dimension);
  const CampaignFiles target = CampaignFiles::in(out.dir, out.checkpoint, dim.dimension());
  const std::uint64_t count = shards[0].config.shard.count;
  std::vector<const std::string*> seen(count, nullptr);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const CampaignState& s = shards[i];
    CampaignConfig same = s.config;
    same.shard = shards[0].config.shard;
    const std::string diff = same.difference(shards[0].config);
    if (!diff.empty())
      throw std::runtime_error(shard_dirs[i] + " is a shard of another campaign than " + shard_dirs[0] + " (" +
                               diff + ")");
    if (s.config.shard.count != count)
      throw std::runtime_error(shard_dirs[i] + " is shard " + s.config.shard.name() + ", " + shard_dirs[0] +
                               " is shard " + shards[0].config.shard.name() + ": not one split");
    const std::string*& slot = seen[s.config.shard.index];
    if (slot) throw std::runtime_error("shard " + s.config.shard.name() + " given twice: " + *slot + " and " + shard_dirs[i]);
    slot = &shard_dirs[i];
    if (!s.complete())
      throw std::runtime_error(shard_dirs[i] + " (shard " + s.config.shard.name() +
                               ") is incomplete: run it to the end first (it resumes from its checkpoint)");
  }
  for (std::uint64_t i = 0; i < count; ++i)
    if (!seen[i]) throw std::runtime_error("shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing");

  CampaignState merged = CampaignState::start([&] {
    CampaignConfig c = shards[0].config;
    c.shard = Shard{};
    return c;
  }());
  for (const CampaignState& s : shards) {
    for (std::size_t f = 0; f < merged.families.size(); ++f) merged.families[f] += s.families[f];
    merged.seconds += s.seconds;
  }
  for (FamilyTally& t : merged.families) t.cursor = merged.config.n;  // the sum of the cursors means nothing

  for (const bool disagreements : {true, false}) {
    std::vector<FindingLine> lines;
    for (const CampaignFiles& f : files) {
      std::vector<FindingLine> part = read_findings(disagreements ? f.disagreements : f.shrunk,
                                                    [&](std::string_view l) { return dim.is_grasp_line(l); });
      lines.insert(lines.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
    }
    std::stable_sort(lines.begin(), lines.end(), [&](const FindingLine& a, const FindingLine& b) {
      return std::make_pair(family_slot(merged.config, a.tag.family), a.tag.index) <
             std::make_pair(family_slot(merged.config, b.tag.family), b.tag.index);
    });
    write_finding_file(merged, disagreements, lines, disagreements ? target.disagreements : target.shrunk,
                       "the shards' finding files");
  }
  write_file_atomically(target.checkpoint, format_state(merged));
  write_summaries(merged, target);
  return merged;
}

}  // namespace fc
