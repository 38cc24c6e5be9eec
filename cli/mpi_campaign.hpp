// One fuzz campaign over the ranks of an MPI job: rank r of P runs shard r/P
// (fuzz/campaign.hpp) in DIR.shards/r-of-P, with its own checkpoint, and when
// every rank is done rank 0 merges the shards (fuzz/campaign_merge.hpp) into
// DIR, which then holds exactly the files a one-process run writes; the
// shards are removed after the merge. A rank that dies leaves its shard's
// checkpoint, and the same command resumes every shard from its own.
#pragma once

#include <functional>
#include <optional>

#include "fuzz/campaign.hpp"

namespace fc::cli {

// The merged run on rank 0, nullopt on the other ranks. Throws as
// run_campaign, and std::runtime_error on every rank when some rank failed.
// A DIR that already holds a checkpoint (a merged campaign) is resumed by
// rank 0 alone, as one process would.
std::optional<CampaignRun> run_campaign_on_ranks(const CampaignConfig& config, const CampaignFiles& files,
                                                 const std::function<void(const CampaignProgress&)>& progress);

}  // namespace fc::cli
