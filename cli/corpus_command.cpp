// fcstudy corpus: the test objects and what the study samples from them.
//   fcstudy corpus objects
//   fcstudy corpus sample  --object NAME [--n 200] [--seed 1] [--mu M] [-o FILE]
//   fcstudy corpus triples --object NAME [--n 200] [--seed 1] [--mu M] [-o FILE.grasps]
//   fcstudy corpus families
//   fcstudy corpus gen --family F[,F...] [--n 1000] [--seed 1] [--expected] [-o FILE.grasps]
// Every number written is exact (format_rational), so a file reads back to
// the very contacts and grasps the study uses.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasps_io.hpp"
#include "corpus/n/n_families.hpp"
#include "corpus/rational_text.hpp"
#include "corpus/test_objects.hpp"
#include "kernels/registry.hpp"

namespace fc::cli {

namespace {

const char* const kDescription =
    "The nine test objects of the study (paper Fig. 6, rebuilt with exact rational\n"
    "boundaries), the contacts and grasps `fcstudy reproduce` samples from them, and\n"
    "the degenerate families the fuzz campaigns draw from.";

const char* const kFooter =
    "Without -o (or with -o -) the output goes to stdout. `fcstudy corpus CMD --help`\n"
    "describes one subcommand.";

const char* const kObjectsDescription =
    "Lists the nine test objects: name (letter-shortname; the letter or the short\n"
    "name alone also selects it), diameter (largest distance between two boundary\n"
    "points) and a one-line description.";

const char* const kSampleDescription =
    "Writes the n contacts sample_contacts(object, n, seed, mu) gives, the ones the\n"
    "study uses: a header comment naming object, seed, n and mu, then one line\n"
    "`x y nx ny` per contact (point, inward normal), every number exact.";

const char* const kTriplesDescription =
    "Writes every triple i < j < k of the sampled contacts (C(n,3) grasps, 1,313,400\n"
    "for n = 200), in lexicographic order, as .grasps lines (13 tokens, exact),\n"
    "streamed: nothing is held in memory but the contacts.";

const char* const kFamiliesDescription =
    "Lists the corpus families of `fcstudy corpus gen`, `fcstudy fuzz` and\n"
    "`fcstudy sweep`: name and what the family stresses. Every family is exact\n"
    "by construction: its degeneracy holds in rationals, not approximately.";

const char* const kGenDescription =
    "Writes n grasps of each family listed (`all` = every family; near:K moves\n"
    "by exactly 2^-K) as .grasps lines, every number exact. Grasp i of a family\n"
    "depends only on (family, seed, i), the same grasps `fcstudy fuzz` tests.";

const char* const kGenFooter =
    "Families (see `fcstudy corpus families`): infinity, collinear, copunctual,\n"
    "boundary, near, near:K, scaled, generic.";

std::string known_objects() {
  std::string known;
  for (const TestObject& o : test_objects()) known += (known.empty() ? "" : ", ") + o.name;
  return known;
}

struct SampleArgs {
  const TestObject* object = nullptr;
  int n = 200;
  std::uint64_t seed = 1;
  mpq_class mu = mpq_class(1120, 6351);
  std::string output;  // "" or "-" = stdout
};

// The options of sample and triples (triples needs n >= 3).
std::shared_ptr<SampleArgs> add_sample_options(CLI::App& app, std::uint64_t min_n) {
  auto s = std::make_shared<SampleArgs>();
  add_value(app, "--object", "NAME", "test object: name, letter or short name (required; see `fcstudy corpus objects`)",
            [s](const std::string& text) {
              s->object = find_test_object(text);
              if (!s->object)
                return "unknown object '" + text + "' (known: " + known_objects() +
                       "; a letter or the short name also works)";
              return std::string();
            })
      ->required();
  add_integer(app, "--n", s->n, min_n, 1000000,
              "contacts, " + std::to_string(min_n) + " to 1000000 (default " + std::to_string(s->n) + ")");
  add_seed(app, s->seed);
  add_positive_rational(app, "--mu", s->mu, "friction coefficient, an exact rational > 0 (default 1120/6351)");
  add_path(app, "-o,--output", s->output, "FILE", "output file, - for stdout (default stdout)");
  return s;
}

// stdout or a file; reports a failure to open.

std::string header_line(const SampleArgs& s, const char* what) {
  return std::string("fcstudy corpus ") + what + ": object " + s.object->name + ", seed " + std::to_string(s.seed) +
         ", n " + std::to_string(s.n) + ", mu " + format_rational(s.mu) + " (" + s.mu.get_str() + ")";
}

int objects_command() {
  std::printf("%-16s %9s  %s\n", "name", "diameter", "description");
  for (const TestObject& o : test_objects())
    std::printf("%-16s %9.2f  %s\n", o.name.c_str(), extent(o).diameter, o.description.c_str());
  return kExitOk;
}

int sample_command(const SampleArgs& s) {
  const char* me = "fcstudy corpus sample";
  const std::vector<Contact> contacts = sample_contacts(*s.object, s.n, s.seed, s.mu);
  OutputFile out;
  if (!out.open(s.output, me)) return kExitFailure;
  *out.out << "# " << header_line(s, "sample") << "\n# x y nx ny (point, inward normal; exact numbers)\n";
  for (const Contact& c : contacts)
    *out.out << format_rational(c.x) << ' ' << format_rational(c.y) << ' ' << format_rational(c.nx) << ' '
             << format_rational(c.ny) << '\n';
  return out.finish(me) ? kExitOk : kExitFailure;
}

int triples_command(const SampleArgs& s) {
  const char* me = "fcstudy corpus triples";
  const std::vector<Contact> contacts = sample_contacts(*s.object, s.n, s.seed, s.mu);
  OutputFile out;
  if (!out.open(s.output, me)) return kExitFailure;
  const std::size_t total = triple_count(contacts.size());
  *out.out << "# " << header_line(s, "triples") << "\n# all C(" << s.n << ", 3) = " << total
           << " triples i < j < k in lexicographic order\n";
  Progress progress("corpus triples " + s.object->name, total);
  Grasp g;
  std::size_t done = 0;
  for_each_triple(contacts.size(), [&](std::size_t i, std::size_t j, std::size_t k) {
    g.contacts[0] = contacts[i];
    g.contacts[1] = contacts[j];
    g.contacts[2] = contacts[k];
    write_grasp_line(*out.out, g);
    if ((++done & 0xfff) == 0) progress.update(done);
  });
  progress.update(total);
  progress.finish();
  return out.finish(me) ? kExitOk : kExitFailure;
}

int families_command() {
  for (const FamilyInfo& f : corpus_families()) std::printf("%-11s %s\n", f.name.c_str(), f.stresses.c_str());
  std::printf("%-11s %s\n", "near:K", "as near, every move exactly 2^-K relative (K from 1 to 1000)");
  return kExitOk;
}

struct GenArgs {
  std::vector<FamilySpec> families;
  std::vector<std::string> n_families;      // N-contact families (corpus/n/n_families.hpp)
  std::vector<std::size_t> contacts{3, 64};  // their N range, lo,hi
  std::uint64_t n = 1000, seed = 1;
  bool expected = false;
  std::string output;  // "" or "-" = stdout
};

int gen_command(const GenArgs& g) {
  const char* me = "fcstudy corpus gen";
  const std::vector<FamilySpec>& families = g.families;
  const std::uint64_t n = g.n, seed = g.seed;
  const bool expected = g.expected;
  std::unique_ptr<Classifier> reference;
  if (expected) reference = std::make_unique<Classifier>("hull-exact", PrecisionChoice{PrecisionChoice::Kind::Exact});
  OutputFile out;
  if (!out.open(g.output, me)) return kExitFailure;
  if (families.empty() && g.n_families.empty()) {
    std::fprintf(stderr, "%s: name --family or --n-family\n", me);
    return kExitBadInput;
  }
  if (g.contacts.size() != 2 || g.contacts[0] > g.contacts[1]) {
    std::fprintf(stderr, "%s: --contacts takes LO,HI with LO <= HI\n", me);
    return kExitBadInput;
  }
  for (const std::string& name : g.n_families) {
    std::string why;
    if (!parse_n_family(name, &why)) {
      std::fprintf(stderr, "%s: %s\n", me, why.c_str());
      return kExitBadInput;
    }
  }
  const std::uint64_t total = n * (families.size() + g.n_families.size());
  Progress progress("corpus gen", total);
  std::uint64_t done = 0;
  for (const FamilySpec& f : families) {
    *out.out << "# fcstudy corpus gen: family " << f.name() << ", seed " << seed << ", grasps 0.." << n - 1
             << (expected ? ", expected verdict from hull-exact" : "") << '\n';
    for (std::uint64_t i = 0; i < n; ++i) {
      Grasp grasp = corpus_grasp(f, seed, i);
      if (reference) grasp.expected = reference->classify(grasp) == Verdict::ForceClosure;
      write_grasp_line(*out.out, grasp);
      if ((++done & 0xff) == 0) progress.update(done);
    }
  }
  for (const std::string& name : g.n_families) {
    const NFamily f = *parse_n_family(name, nullptr);
    *out.out << "# fcstudy corpus gen: N-contact family " << name << ", N " << g.contacts[0] << ".." << g.contacts[1]
             << ", seed " << seed << ", grasps 0.." << n - 1
             << (expected ? ", expected verdict from hull-exact" : "") << '\n';
    for (std::uint64_t i = 0; i < n; ++i) {
      Grasp grasp;
      NGrasp many = n_family_grasp(f, seed, i, g.contacts[0], g.contacts[1]);
      grasp.many = std::make_shared<const NGrasp>(std::move(many));
      if (reference) {
        NGrasp stated = *grasp.many;
        stated.expected = reference->classify(grasp) == Verdict::ForceClosure;
        grasp.many = std::make_shared<const NGrasp>(std::move(stated));
      }
      write_grasp_line(*out.out, grasp);
      if ((++done & 0xff) == 0) progress.update(done);
    }
  }
  progress.update(total);
  progress.finish();
  return out.finish(me) ? kExitOk : kExitFailure;
}

}  // namespace

void add_corpus_command(CommandLine& cli) {
  CLI::App* corpus =
      cli.add_command(cli.root(), "corpus", "the test objects and the degenerate families: list, sample, generate",
                      kDescription, kFooter);

  CLI::App* objects =
      cli.add_command(*corpus, "objects", "list the objects: name, diameter, description", kObjectsDescription);
  cli.on_run(objects, [] { return objects_command(); });

  CLI::App* sample = cli.add_command(*corpus, "sample", "the n contacts, one `x y nx ny` line each (exact numbers)",
                                     kSampleDescription);
  const auto sample_args = add_sample_options(*sample, 1);
  cli.on_run(sample, [sample_args] { return sample_command(*sample_args); });

  CLI::App* triples = cli.add_command(
      *corpus, "triples", "all C(n,3) grasps i < j < k of those contacts as a .grasps file", kTriplesDescription);
  const auto triples_args = add_sample_options(*triples, 3);
  cli.on_run(triples, [triples_args] { return triples_command(*triples_args); });

  CLI::App* families = cli.add_command(
      *corpus, "families", "list the degenerate corpus families the fuzz campaigns draw from", kFamiliesDescription);
  cli.on_run(families, [] { return families_command(); });

  CLI::App* gen = cli.add_command(*corpus, "gen", "n grasps of a family (exact by construction) as a .grasps file",
                                  kGenDescription, kGenFooter);
  auto g = std::make_shared<GenArgs>();
  add_family_list(*gen, "--family", g->families, "families, comma-separated, `all` for every one");
  gen->add_option("--n-family", g->n_families,
                  "N-contact families as `n` lines: n-generic, n-line, n-zero-torque,\n"
                  "n-repeated, n-boundary, n-scaled (comma-separated)")
      ->delimiter(',')
      ->type_name("LIST");
  add_integer_list(*gen, "--contacts", g->contacts, 1, 100000, "LO,HI: the N range of --n-family (default 3,64)");
  add_integer(*gen, "--n", g->n, 1, 100000000, "grasps a family, 1 to 100000000 (default 1000)");
  add_seed(*gen, g->seed, "corpus seed");
  gen->add_flag("--expected", g->expected,
                "append each grasp's exact verdict (hull-exact), making the\nfile a regression corpus");
  add_path(*gen, "-o,--output", g->output, "FILE", "output file, - for stdout (default stdout)");
  cli.on_run(gen, [g] { return gen_command(*g); });

  add_corpus3d_commands(cli, *corpus);
}

}  // namespace fc::cli
