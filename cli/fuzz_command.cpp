// fcstudy fuzz: differential campaigns of one build against the exact
// reference (fuzz/campaign.hpp), planar, spatial (--dim 3) or of N contacts
// (--dim n), the merge of their shards, and the report over every kernel x
// precision x family.
//   fcstudy fuzz [--dim 2|3|n] --kernel K --precision P --family F[,F...] [--n N] [--seed S] [--threads T]
//                [--shard i/n] [--checkpoint FILE] [-o DIR] [...]
//   fcstudy fuzz merge -o DIR SHARD_DIR...
//   fcstudy fuzz report [...]
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/fuzz_options.hpp"
#include "cli/mpi_campaign.hpp"
#include "cli/mpi_world.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "fuzz/campaign.hpp"
#include "fuzz/campaign_merge.hpp"
#include "kernels/3d/registry3.hpp"

namespace fc::cli {

namespace {

const char* const kDescription =
    "A differential campaign: n grasps of each family (fcstudy corpus families;\n"
    "`all` = every family) go through the build under test (kernel at precision)\n"
    "and through the exact reference; the disagreements are counted per family,\n"
    "saved as they are found with their exact verdict, and each is shrunk to a\n"
    "simpler grasp that still disagrees where one exists. `fcstudy fuzz merge`\n"
    "joins the shards of a campaign; `fcstudy fuzz report` runs every build.\n"
    "--dim 3 makes it a spatial campaign: the 3D families (fcstudy corpus\n"
    "families3, e.g. tangent/circular, near:40), any 3D kernel x precision\n"
    "(fcstudy kernels) against hull-exact 3D, whose own `?` answers are counted\n"
    "(ref?) and never compared; the findings are .grasps3 lines.\n"
    "--dim n makes it an N-contact campaign: the N-contact families (n-generic,\n"
    "n-line, n-zero-torque, n-repeated, n-boundary, n-scaled; fcstudy corpus gen\n"
    "--n-family), N drawn from --contacts LO,HI, any N-contact kernel x precision\n"
    "(ns-n, qhull, lp) against hull-exact over all the wrenches; the findings are\n"
    "`n` lines of .grasps files (fcstudy classify reads them).";

const char* const kFooter =
    "Stopping a campaign at any moment loses nothing: run the same command again\n"
    "and it resumes from its checkpoint (a different configuration in the same\n"
    "directory is refused). Grasp i of a family depends only on (family, seed, i).\n"
    "The table of counts goes to stdout (and summary.txt); `undecided` counts the\n"
    "interval build's '?' answers, which are never disagreements.\n"
    "Exit status: 0 done, 1 failure (or a disagreement with --expect-none), 2 bad usage.";

const char* const kMergeDescription =
    "Joins the directories of the n shards (--shard i/n) of one campaign, each run\n"
    "to completion, into DIR: the same checkpoint (shard 0/1), finding files and\n"
    "summaries a single run of the whole campaign writes. Refuses shards of\n"
    "different campaigns, a missing, repeated or incomplete shard.";

struct CampaignArgs {
  CampaignConfig config;
  std::string families;  // as given: read once the dimension is known
  std::string dir, checkpoint;
  bool expect_none = false, no_shrink = false;
  double epsilon = 0;                      // 0: not given (a given one is > 0)
  const CLI::Option* kernel = nullptr;     // given or not
  const CLI::Option* precision = nullptr;  // given or not
  const CLI::Option* facets = nullptr;     // given or not
  const CLI::Option* recheck = nullptr;    // given or not
  const CLI::Option* contacts = nullptr;   // given or not
};

struct MergeArgs {
  std::string out;
  std::vector<std::string> dirs;
};

std::string default_dir(const CampaignConfig& c) {
  std::string p = c.precision.name();
  for (char& ch : p)
    if (ch == ':') ch = '-';
  const char* prefix = c.dimension == Dimension::Spatial    ? "fuzz3d-"
                       : c.dimension == Dimension::Contacts ? "fuzzn-"
                                                            : "fuzz-";
  return prefix + c.kernel + "-" + p;
}

int campaign(CampaignArgs& a) {
  const char* me = "fcstudy fuzz";
  CampaignConfig& c = a.config;
  if (a.kernel->count() == 0 || a.precision->count() == 0 || a.families.empty()) {
    std::fprintf(stderr, "%s: --kernel, --precision and --family are required (see --help)\n", me);
    return kExitBadInput;
  }
  if (a.facets->count() > 0 && c.dimension != Dimension::Spatial) {
    std::fprintf(stderr, "%s: --facets is for spatial campaigns (--dim 3)\n", me);
    return kExitBadInput;
  }
  if (a.recheck->count() > 0 && !c.fast_reference()) {
    std::fprintf(stderr, "%s: --recheck-share is for --reference %s (planar)\n", me, kFastReference);
    return kExitBadInput;
  }
  if (a.contacts->count() > 0 && c.dimension != Dimension::Contacts) {
    std::fprintf(stderr, "%s: --contacts is for N-contact campaigns (--dim n)\n", me);
    return kExitBadInput;
  }
  const CampaignDimension& dim = campaign_dimension(c.dimension);
  std::string why;
  if (!resolve_fuzz_names(dim, a.families, c.families, {c.kernel, c.reference}, why)) {
    std::fprintf(stderr, "%s: %s\n", me, why.c_str());
    return kExitBadInput;
  }
  if (a.no_shrink) c.shrink_budget = 0;
  if (a.epsilon > 0) c.options.zc_epsilon = a.epsilon;
  std::string& dir = a.dir;
  const bool expect_none = a.expect_none;
  try {  // the registry's refusals are usage errors, found before any file is written
    dim.check_build(c.kernel, c.precision, c.options);
    dim.check_build(c.reference, c.reference_precision(), c.options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitBadInput;
  }
  if (dir.empty()) dir = default_dir(c);
  const CampaignFiles files = CampaignFiles::in(dir, a.checkpoint, c.dimension);

  std::unique_ptr<Progress> bar;
  std::string bar_family;
  auto progress = [&](const CampaignProgress& p) {
    if (!bar || bar_family != p.family) {
      bar_family = p.family;
      bar = std::make_unique<Progress>("fuzz " + c.kernel + " " + c.precision.name() + " " + bar_family, p.total);
    }
    bar->update(p.done);
  };
  CampaignRun run;
  try {
    if (mpi::world().several()) {  // mpirun -n P: the ranks are the shards, rank 0 merges and reports
      std::optional<CampaignRun> merged = run_campaign_on_ranks(c, files, progress);
      if (!merged) return kExitOk;
      run = std::move(*merged);
    } else {
      run = run_campaign(c, files, progress);
    }
    bar.reset();  // ends the last progress line before the table
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitFailure;
  }
  if (run.resumed)
    std::fprintf(stderr, "%s: resumed from %s (%llu grasps already tested)\n", me, files.checkpoint.c_str(),
                 static_cast<unsigned long long>(run.already_tested));
  write_summary_text(std::cout, run.state);
  std::printf("\nfindings: %s, %s\n", files.disagreements.c_str(), files.shrunk.c_str());
  if (expect_none && run.state.total().disagreements > 0) {
    std::fprintf(stderr, "%s: %llu disagreements with the exact reference (--expect-none)\n", me,
                 static_cast<unsigned long long>(run.state.total().disagreements));
    return kExitFailure;
  }
  return kExitOk;
}

int merge(const MergeArgs& a) {
  const char* me = "fcstudy fuzz merge";
  const std::string& out = a.out;
  const std::vector<std::string>& dirs = a.dirs;
  const CampaignFiles files = CampaignFiles::in(out);
  for (const std::string& d : dirs)
    if (CampaignFiles::in(d).checkpoint == files.checkpoint) {
      std::fprintf(stderr, "%s: the output directory %s is one of the shards\n", me, out.c_str());
      return kExitBadInput;
    }
  try {
    const CampaignState merged = merge_campaigns(dirs, files);
    write_summary_text(std::cout, merged);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

void add_fuzz_command(CommandLine& cli) {
  CLI::App* fuzz = cli.add_command(cli.root(), "fuzz", "differential campaigns of a build against the exact reference",
                                   kDescription, kFooter);
  auto a = std::make_shared<CampaignArgs>();
  CampaignConfig& c = a->config;
  add_dimension(*fuzz, c.dimension);
  a->kernel = add_fuzz_kernel(*fuzz, "--kernel", c.kernel,
                              "the kernel under test (required; see `fcstudy kernels`,\n"
                              "the 3D kernels with --dim 3)");
  a->precision = add_precision(*fuzz, "--precision", c.precision,
                               "its precision: double | interval | exact | filtered | mpfr:BITS (required)");
  add_fuzz_families(*fuzz, "--family", a->families,
                    "families, comma-separated, `all` for every one (required;\n"
                    "with --dim 3 the 3D ones, e.g. tangent/circular,scaled)");
  add_integer(*fuzz, "--n", c.n, 1, std::uint64_t(1) << 40,
              "grasps a family, over all shards, 1 to 2^40 (default " + std::to_string(c.n) + ")");
  add_seed(*fuzz, c.seed, "corpus seed");
  add_threads(*fuzz, c.threads);
  add_integer(*fuzz, "--chunk", c.chunk, 0, 1 << 16,
              "planar: grasps a thread decides in one batch call before the\n"
              "reference sees them, 0 one at a time; every count is the same\n"
              "(default " + std::to_string(c.chunk) + ")",
              "N");
  add_value(*fuzz, "--shard", "i/n",
            "test only the i-th of n contiguous slices of every family's\n"
            "indices; `fcstudy fuzz merge` joins the n directories into\n"
            "exactly the result of one run (default 0/1, all of them)",
            [a](const std::string& text) {
              std::string why;
              const auto shard = parse_shard(text, &why);
              if (!shard) return why;
              a->config.shard = *shard;
              return std::string();
            });
  add_path(*fuzz, "--checkpoint", a->checkpoint, "FILE", "where the state goes (default DIR/checkpoint)");
  add_path(*fuzz, "-o,--output", a->dir, "DIR",
           "the campaign directory (default fuzz-KERNEL-PRECISION):\n"
           "checkpoint, disagreements.grasps, shrunk.grasps (.grasps3\n"
           "with --dim 3), summary.json, summary.txt (fuzz3d-... with\n"
           "--dim 3, fuzzn-... with --dim n)");
  add_fuzz_kernel(*fuzz, "--reference", c.reference,
                  "the exact kernel to trust (default " + c.reference + "; ns-hom is faster);\n" +
                      std::string(kFastReference) + ", planar: the fast reference, run at precision\n"
                      "filtered (certified), " + kRecheckReference + " rechecking every disagreement\n"
                      "and a seeded sample (--recheck-share)");
  a->recheck = add_integer(*fuzz, "--recheck-share", c.recheck_share, 0, std::uint64_t(1) << 40,
              "with --reference " + std::string(kFastReference) + ": " + kRecheckReference +
                  " also rechecks 1 grasp in N, seeded,\n0 for the disagreements only (default " +
                  std::to_string(c.recheck_share) + ")",
              "N");
  a->facets = add_integer(*fuzz, "--facets", c.options.facets, kMinPyramidFacets, kMaxPyramidFacets,
                          "--dim 3, the 6D peers: edges of a circular cone's inscribed\n"
                          "pyramid, " + std::to_string(kMinPyramidFacets) + " to " +
                              std::to_string(kMaxPyramidFacets) + " (default " +
                              std::to_string(c.options.facets) + ")",
                          "K");
  a->contacts = add_contacts_range(*fuzz, c.options);
  CLI::Option* budget = add_integer(*fuzz, "--shrink-budget", c.shrink_budget, 0, 1000000,
                                    "kernel+reference evaluations spent shrinking one disagreement,\n"
                                    "0 to 1000000 (default " +
                                        std::to_string(c.shrink_budget) + "; not with --no-shrink)",
                                    "B");
  fuzz->add_flag("--no-shrink", a->no_shrink, "the same as --shrink-budget 0")->excludes(budget);
  add_positive_double(*fuzz, "--epsilon", a->epsilon, "zc's termination tolerance, > 0 (default 1e-6)");
  fuzz->add_flag("--expect-none", a->expect_none,
                 "exit 1 if any disagreement is found (for builds that must\n"
                 "never disagree: filtered, exact)");
  cli.on_run(fuzz, [a] { return campaign(*a); });

  CLI::App* merge_app = cli.add_command(
      *fuzz, "merge", "join the shards of one campaign into the result of a single run", kMergeDescription);
  auto m = std::make_shared<MergeArgs>();
  add_path(*merge_app, "-o,--output", m->out, "DIR", "the merged campaign's directory (required)")->required();
  merge_app->add_option("SHARD_DIR", m->dirs, "the shards' directories (required)")
      ->type_name("DIR")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cli.on_run(merge_app, [m] { return merge(*m); });

  add_fuzz_report_command(cli, *fuzz);
}

}  // namespace fc::cli
