// `fcstudy fuzz merge`: the shards of one campaign, run on separate machines
// (`--shard i/n`), merged into the campaign one machine would have run. The
// merged directory holds exactly what a single run writes: the counts are
// sums, the finding files the shards' lines in (family, index) order.
#pragma once

#include <string>
#include <vector>

#include "fuzz/campaign.hpp"

namespace fc {

// The shards' checkpoints say their dimension; the finding files of `out`
// are that dimension's (out.dir and out.checkpoint are what is used).
// Throws std::runtime_error if a directory is not a campaign, the shards are
// of different campaigns, a shard is missing, repeated or incomplete.
CampaignState merge_campaigns(const std::vector<std::string>& shard_dirs, const CampaignFiles& out);

}  // namespace fc
