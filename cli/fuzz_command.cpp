// fcstudy fuzz: differential campaigns of one build against the exact
// reference (fuzz/campaign.hpp), the merge of their shards, and the report
// over every kernel x precision x family.
//   fcstudy fuzz --kernel K --precision P --family F[,F...] [--n N] [--seed S] [--threads T]
//                [--shard i/n] [--checkpoint FILE] [-o DIR] [...]
//   fcstudy fuzz merge -o DIR SHARD_DIR...
//   fcstudy fuzz report [...]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/option_reader.hpp"
#include "cli/option_values.hpp"
#include "cli/progress.hpp"
#include "fuzz/campaign.hpp"
#include "fuzz/campaign_merge.hpp"

namespace fc::cli {

namespace {

const char* const kHelp =
    "usage: fcstudy fuzz --kernel K --precision P --family F[,F...] [--n 10000] [--seed 1]\n"
    "                    [--threads T] [--shard i/n] [--checkpoint FILE] [-o DIR]\n"
    "                    [--reference hull-exact] [--shrink-budget 400 | --no-shrink]\n"
    "                    [--epsilon E] [--expect-none]\n"
    "       fcstudy fuzz merge -o DIR SHARD_DIR...\n"
    "       fcstudy fuzz report [--help for its options]\n"
    "\n"
    "A differential campaign: n grasps of each family (fcstudy corpus families;\n"
    "`all` = every family) go through the build under test (kernel at precision)\n"
    "and through the exact reference; the disagreements are counted per family,\n"
    "saved as they are found with their exact verdict, and each is shrunk to a\n"
    "simpler grasp that still disagrees where one exists.\n"
    "\n"
    "  -o DIR            the campaign directory (default fuzz-KERNEL-PRECISION):\n"
    "                    checkpoint, disagreements.grasps, shrunk.grasps,\n"
    "                    summary.json, summary.txt\n"
    "  --checkpoint FILE where the state goes (default DIR/checkpoint)\n"
    "  --threads T       worker threads (default: all cores); results never depend on it\n"
    "  --shard i/n       test only the i-th of n contiguous slices of every family's\n"
    "                    indices; `fcstudy fuzz merge` joins the n directories into\n"
    "                    exactly the result of one run\n"
    "  --reference R     the exact kernel to trust (default hull-exact; ns-hom is faster)\n"
    "  --shrink-budget B kernel+reference evaluations spent shrinking one disagreement\n"
    "  --no-shrink       the same as --shrink-budget 0\n"
    "  --epsilon E       zc's termination tolerance\n"
    "  --expect-none     exit 1 if any disagreement is found (for builds that must\n"
    "                    never disagree: filtered, exact)\n"
    "\n"
    "Stopping a campaign at any moment loses nothing: run the same command again\n"
    "and it resumes from its checkpoint (a different configuration in the same\n"
    "directory is refused). Grasp i of a family depends only on (family, seed, i).\n"
    "The table of counts goes to stdout (and summary.txt); `undecided` counts the\n"
    "interval build's '?' answers, which are never disagreements.\n"
    "Exit status: 0 done, 1 failure (or a disagreement with --expect-none), 2 bad usage.\n";

const char* const kMergeHelp =
    "usage: fcstudy fuzz merge -o DIR SHARD_DIR...\n"
    "\n"
    "Joins the directories of the n shards (--shard i/n) of one campaign, each run\n"
    "to completion, into DIR: the same checkpoint (shard 0/1), finding files and\n"
    "summaries a single run of the whole campaign writes. Refuses shards of\n"
    "different campaigns, a missing, repeated or incomplete shard.\n";

std::string default_dir(const CampaignConfig& c) {
  std::string p = c.precision.name();
  for (char& ch : p)
    if (ch == ':') ch = '-';
  return "fuzz-" + c.kernel + "-" + p;
}

int campaign(const Args& args) {
  const char* me = "fcstudy fuzz";
  CampaignConfig c;
  std::string dir, checkpoint;
  bool have_kernel = false, have_precision = false, expect_none = false;
  OptionReader o(args, 0, me);
  while (o.next({"--no-shrink", "--expect-none"},
                {"--kernel", "--precision", "--family", "--n", "--seed", "--threads", "--shard", "--checkpoint", "-o",
                 "--output", "--reference", "--shrink-budget", "--epsilon"})) {
    const std::string& v = o.value();
    std::string why;
    long long x = 0;
    if (o.help()) {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (o.is("--no-shrink")) {
      c.shrink_budget = 0;
    } else if (o.is("--expect-none")) {
      expect_none = true;
    } else if (o.is("--kernel")) {
      c.kernel = v;
      have_kernel = true;
    } else if (o.is("--precision")) {
      const auto p = parse_precision(v, &why);
      if (!p) return o.bad_value(why);
      c.precision = *p;
      have_precision = true;
    } else if (o.is("--family")) {
      const auto f = parse_family_list(v, &why);
      if (!f) return o.bad_value(why);
      c.families = *f;
    } else if (o.is("--n")) {
      if (!parse_count(v, 1, 1LL << 40, x)) return o.bad_value("an integer from 1 to 2^40");
      c.n = static_cast<std::uint64_t>(x);
    } else if (o.is("--seed")) {
      if (!parse_count(v, 0, 0x7fffffffffffffffLL, x)) return o.bad_value("a non-negative integer");
      c.seed = static_cast<std::uint64_t>(x);
    } else if (o.is("--threads")) {
      if (!parse_count(v, 1, 1024, x)) return o.bad_value("an integer from 1 to 1024");
      c.threads = static_cast<int>(x);
    } else if (o.is("--shard")) {
      const auto s = parse_shard(v, &why);
      if (!s) return o.bad_value(why);
      c.shard = *s;
    } else if (o.is("--checkpoint")) {
      if (v.empty()) return o.bad_value("a file name");
      checkpoint = v;
    } else if (o.is("-o") || o.is("--output")) {
      if (v.empty()) return o.bad_value("a directory name");
      dir = v;
    } else if (o.is("--reference")) {
      c.reference = v;
    } else if (o.is("--shrink-budget")) {
      if (!parse_count(v, 0, 1000000, x)) return o.bad_value("an integer from 0 to 1000000");
      c.shrink_budget = static_cast<int>(x);
    } else {  // --epsilon
      char* end = nullptr;
      c.options.zc_epsilon = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(c.options.zc_epsilon > 0)) return o.bad_value("a positive number");
    }
  }
  if (o.failed()) return kExitBadInput;
  if (!have_kernel || !have_precision || c.families.empty()) {
    std::fprintf(stderr, "%s: --kernel, --precision and --family are required (see --help)\n", me);
    return kExitBadInput;
  }
  try {  // the registry's refusals are usage errors, found before any file is written
    Classifier(c.kernel, c.precision, c.options);
    Classifier(c.reference, PrecisionChoice{PrecisionChoice::Kind::Exact});
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return kExitBadInput;
  }
  if (dir.empty()) dir = default_dir(c);
  const CampaignFiles files = CampaignFiles::in(dir, checkpoint);

  std::unique_ptr<Progress> bar;
  std::string bar_family;
  auto progress = [&](const CampaignProgress& p) {
    if (!bar || bar_family != p.family.name()) {
      bar_family = p.family.name();
      bar = std::make_unique<Progress>("fuzz " + c.kernel + " " + c.precision.name() + " " + bar_family, p.total);
    }
    bar->update(p.done);
  };
  CampaignRun run;
  try {
    run = run_campaign(c, files, progress);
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

int merge(const Args& args) {
  const char* me = "fcstudy fuzz merge";
  std::string out;
  std::vector<std::string> dirs;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kMergeHelp, stdout);
      return kExitOk;
    }
    if (a == "-o" || a == "--output") {
      if (i + 1 >= args.size() || args[i + 1].empty()) {
        std::fprintf(stderr, "%s: %s needs a directory\n", me, a.c_str());
        return kExitBadInput;
      }
      out = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "%s: unknown option '%s' (see --help)\n", me, a.c_str());
      return kExitBadInput;
    } else {
      dirs.push_back(a);
    }
  }
  if (out.empty() || dirs.empty()) {
    std::fprintf(stderr, "%s: give -o DIR and the shards' directories (see --help)\n", me);
    return kExitBadInput;
  }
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

int fuzz_command(const Args& args) {
  if (args.empty()) {
    std::fputs(kHelp, stderr);
    return kExitBadInput;
  }
  if (args[0] == "merge") return merge(args);
  if (args[0] == "report") return fuzz_report_command(args);
  return campaign(args);
}

}  // namespace fc::cli
