#include "cli/mpi_campaign.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/mpi_world.hpp"
#include "fuzz/campaign_merge.hpp"

namespace fc::cli {

namespace {

std::string shard_dir(const std::string& dir, int rank, int size) {
  return dir + ".shards/" + std::to_string(rank) + "-of-" + std::to_string(size);
}

}  // namespace

std::optional<CampaignRun> run_campaign_on_ranks(const CampaignConfig& config, const CampaignFiles& files,
                                                 const std::function<void(const CampaignProgress&)>& progress) {
  const mpi::World w = mpi::world();
  if (config.shard.count != 1)
    throw std::invalid_argument("--shard and an MPI job do not go together: the ranks are the shards");
  if (files.checkpoint != CampaignFiles::in(files.dir).checkpoint)
    throw std::invalid_argument("--checkpoint is not for an MPI job: each rank keeps its shard's checkpoint");
  // Decided by every rank before any rank writes: DIR/checkpoint appears only at the merge.
  if (std::filesystem::exists(files.checkpoint)) {
    if (w.rank != 0) return std::nullopt;
    return run_campaign(config, files, progress);
  }

  CampaignConfig mine = config;
  mine.shard = {static_cast<std::uint64_t>(w.rank), static_cast<std::uint64_t>(w.size)};
  std::string failure;
  try {
    run_campaign(mine, CampaignFiles::in(shard_dir(files.dir, w.rank, w.size)),
                 w.rank == 0 ? progress : std::function<void(const CampaignProgress&)>());
  } catch (const std::exception& e) {
    failure = e.what();
    std::fprintf(stderr, "fcstudy fuzz: rank %d of %d: %s\n", w.rank, w.size, failure.c_str());
  }
  if (!mpi::all(failure.empty()))
    throw std::runtime_error(failure.empty() ? "another rank failed; rerun the same command to resume the shards"
                                             : failure);
  if (w.rank != 0) return std::nullopt;

  std::vector<std::string> shards;
  for (int r = 0; r < w.size; ++r) shards.push_back(shard_dir(files.dir, r, w.size));
  CampaignRun run;
  run.state = merge_campaigns(shards, files);
  std::filesystem::remove_all(files.dir + ".shards");  // the merged checkpoint holds all they held
  return run;
}

}  // namespace fc::cli
