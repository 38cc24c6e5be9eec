// fcstudy corpus families3 | gen3d: the 3D degenerate families
// (corpus/3d/degenerate_corpus3.hpp), listed, and n grasps of each written as
// a .grasps3 file, optionally with the exact verdict of the independent
// reference (hull-exact) appended to each line.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/output_file.hpp"
#include "cli/progress.hpp"
#include "corpus/3d/degenerate_corpus3.hpp"
#include "corpus/3d/grasps3_io.hpp"
#include "kernels/3d/hull_exact3d.hpp"

namespace fc::cli {

namespace {

const char* const kGen3dDescription =
    "Writes n grasps of each named 3D family as a .grasps3 file. Each family is\n"
    "exact by construction (its degeneracy holds in rationals) and grasp i depends\n"
    "only on (family, seed, i). A family name may end in /circular or /polyhedral\n"
    "to fix the cone kind; otherwise each grasp picks one.";

const char* const kGen3dFooter =
    "--expected appends each grasp's exact verdict from hull-exact, the reference\n"
    "independent of the Prop. 5 reduction; a grasp it cannot decide (a circular cone\n"
    "whose sandwich never closes) keeps no expected verdict and is counted on stderr.";

struct Gen3dArgs {
  std::vector<FamilySpec3> families;
  std::uint64_t n = 1000, seed = 1;
  bool expected = false;
  std::string output;  // "" or "-" = stdout
};

int families3_command() {
  for (const FamilyInfo3& f : families3()) std::printf("%-14s %s\n", f.name.c_str(), f.stresses.c_str());
  std::printf("%-14s %s\n", "near:K", "as near, every move exactly 2^-K relative (K from 1 to 1000)");
  std::printf("%-14s %s\n", "F/circular", "family F with circular cones only (F/polyhedral: polyhedral only)");
  return kExitOk;
}

int gen3d_command(const Gen3dArgs& g) {
  const char* me = "fcstudy corpus gen3d";
  OutputFile out;
  if (!out.open(g.output, me)) return kExitFailure;
  const std::uint64_t total = g.n * g.families.size();
  Progress progress("corpus gen3d", total);
  std::uint64_t done = 0, undecided = 0;
  for (const FamilySpec3& f : g.families) {
    *out.out << "# fcstudy corpus gen3d: family " << f.name() << ", seed " << g.seed << ", grasps 0.." << g.n - 1
             << (g.expected ? ", expected verdict from hull-exact" : "") << '\n';
    for (std::uint64_t i = 0; i < g.n; ++i) {
      Grasp3 grasp = corpus_grasp3(f, g.seed, i);
      grasp.expected.reset();
      if (g.expected) {
        const Verdict v = hull_exact3d(grasp);
        if (v == Verdict::Undecided) ++undecided;
        else grasp.expected = v == Verdict::ForceClosure;
      }
      write_grasp3_line(*out.out, grasp);
      if ((++done & 0xff) == 0) progress.update(done);
    }
  }
  progress.update(total);
  progress.finish();
  if (undecided)
    std::fprintf(stderr, "%s: hull-exact left %llu of %llu grasps undecided (written without a verdict)\n", me,
                 static_cast<unsigned long long>(undecided), static_cast<unsigned long long>(total));
  return out.finish(me) ? kExitOk : kExitFailure;
}

}  // namespace

void add_corpus3d_commands(CommandLine& cli, CLI::App& corpus) {
  CLI::App* families = cli.add_command(corpus, "families3", "list the 3D degenerate corpus families",
                                       "Lists the 3D families of `fcstudy corpus gen3d`, each with what it stresses.");
  cli.on_run(families, [] { return families3_command(); });

  CLI::App* gen = cli.add_command(corpus, "gen3d", "n grasps of a 3D family (exact by construction) as .grasps3",
                                  kGen3dDescription, kGen3dFooter);
  auto g = std::make_shared<Gen3dArgs>();
  add_value(*gen, "--family", "LIST", "3D families, comma-separated, `all` for every one (required)",
            [g](const std::string& text) {
              std::string why;
              const auto list = parse_family3_list(text, &why);
              if (!list) return why;
              g->families = *list;
              return std::string();
            })
      ->required();
  add_integer(*gen, "--n", g->n, 1, 100000000, "grasps a family, 1 to 100000000 (default 1000)");
  add_seed(*gen, g->seed, "corpus seed");
  gen->add_flag("--expected", g->expected,
                "append each grasp's exact verdict (hull-exact), making the\nfile a regression corpus");
  add_path(*gen, "-o,--output", g->output, "FILE", "output file, - for stdout (default stdout)");
  cli.on_run(gen, [g] { return gen3d_command(*g); });
}

}  // namespace fc::cli
