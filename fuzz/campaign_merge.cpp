#include "fuzz/campaign_merge.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "corpus/durable_file.hpp"
#include "fuzz/findings_file.hpp"

namespace fc {

namespace {

CampaignState load_state(const CampaignFiles& files) {
  std::ifstream in(files.checkpoint, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + files.checkpoint + " (is it a campaign directory?)");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_state(s.str(), files.checkpoint);
}

}  // namespace

CampaignState merge_campaigns(const std::vector<std::string>& shard_dirs, const CampaignFiles& out) {
  if (shard_dirs.empty()) throw std::runtime_error("nothing to merge: give the shards' directories");
  std::vector<CampaignState> shards;
  std::vector<CampaignFiles> files;
  for (const std::string& dir : shard_dirs) {
    files.push_back(CampaignFiles::in(dir));
    shards.push_back(load_state(files.back()));
  }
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

  std::map<std::string, std::size_t> slot;
  for (std::size_t i = 0; i < merged.config.families.size(); ++i) slot[merged.config.families[i].name()] = i;
  for (const bool disagreements : {true, false}) {
    std::vector<FindingLine> lines;
    for (const CampaignFiles& f : files) {
      std::vector<FindingLine> part = read_findings(disagreements ? f.disagreements : f.shrunk);
      lines.insert(lines.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
    }
    std::stable_sort(lines.begin(), lines.end(), [&](const FindingLine& a, const FindingLine& b) {
      return std::make_pair(slot[a.tag.family], a.tag.index) < std::make_pair(slot[b.tag.family], b.tag.index);
    });
    std::vector<std::uint64_t> per_family(merged.families.size(), 0);
    for (const FindingLine& l : lines)
      if (slot.count(l.tag.family)) ++per_family[slot[l.tag.family]];
    for (std::size_t i = 0; i < per_family.size(); ++i) {
      const std::uint64_t want = disagreements ? merged.families[i].disagreements : merged.families[i].shrunk;
      if (per_family[i] != want || lines.size() != std::accumulate(per_family.begin(), per_family.end(), std::uint64_t{0}))
        throw std::runtime_error("the shards' finding files hold " + std::to_string(per_family[i]) +
                                 " findings of family " + merged.config.families[i].name() +
                                 " but their checkpoints count " + std::to_string(want));
    }
    std::string text = findings_header(merged.config, disagreements ? "disagreements" : "shrunk disagreements");
    for (const FindingLine& l : lines) text += l.text + "\n";
    write_file_atomically(disagreements ? out.disagreements : out.shrunk, text);
  }
  write_file_atomically(out.checkpoint, format_state(merged));
  write_summaries(merged, out);
  return merged;
}

}  // namespace fc
