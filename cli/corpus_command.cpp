// fcstudy corpus: the test objects and what the study samples from them.
//   fcstudy corpus objects
//   fcstudy corpus sample  --object NAME [--n 200] [--seed 1] [--mu M] [-o FILE]
//   fcstudy corpus triples --object NAME [--n 200] [--seed 1] [--mu M] [-o FILE.grasps]
//   fcstudy corpus families
//   fcstudy corpus gen --family F[,F...] [--n 1000] [--seed 1] [--expected] [-o FILE.grasps]
// Every number written is exact (format_rational), so a file reads back to
// the very contacts and grasps the study uses.
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/option_reader.hpp"
#include "cli/option_values.hpp"
#include "cli/progress.hpp"
#include "corpus/degenerate_corpus.hpp"
#include "corpus/grasps_io.hpp"
#include "corpus/rational_text.hpp"
#include "corpus/test_objects.hpp"
#include "kernels/registry.hpp"

namespace fc::cli {

namespace {

const char* const kHelp =
    "usage: fcstudy corpus objects\n"
    "       fcstudy corpus sample  --object NAME [--n 200] [--seed 1] [--mu 1120/6351] [-o FILE]\n"
    "       fcstudy corpus triples --object NAME [--n 200] [--seed 1] [--mu 1120/6351] [-o FILE.grasps]\n"
    "       fcstudy corpus families\n"
    "       fcstudy corpus gen --family F[,F...] [--n 1000] [--seed 1] [--expected] [-o FILE.grasps]\n"
    "\n"
    "The nine test objects of the study (paper Fig. 6, rebuilt with exact rational\n"
    "boundaries) and the contacts and grasps `fcstudy reproduce` samples from them.\n"
    "  objects   list the objects: name, diameter, description\n"
    "  sample    the n contacts, one `x y nx ny` line each (exact numbers)\n"
    "  triples   all C(n,3) grasps i < j < k of those contacts as a .grasps file\n"
    "  families  list the degenerate corpus families the fuzz campaigns draw from\n"
    "  gen       n grasps of a family (exact by construction) as a .grasps file\n"
    "Without -o (or with -o -) the output goes to stdout. `fcstudy corpus CMD --help`\n"
    "describes one subcommand.\n";

const char* const kObjectsHelp =
    "usage: fcstudy corpus objects\n"
    "\n"
    "Lists the nine test objects: name (letter-shortname; the letter or the short\n"
    "name alone also selects it), diameter (largest distance between two boundary\n"
    "points) and a one-line description.\n";

const char* const kSampleHelp =
    "usage: fcstudy corpus sample --object NAME [--n 200] [--seed 1] [--mu 1120/6351] [-o FILE]\n"
    "\n"
    "Writes the n contacts sample_contacts(object, n, seed, mu) gives, the ones the\n"
    "study uses: a header comment naming object, seed, n and mu, then one line\n"
    "`x y nx ny` per contact (point, inward normal), every number exact.\n";

const char* const kTriplesHelp =
    "usage: fcstudy corpus triples --object NAME [--n 200] [--seed 1] [--mu 1120/6351] [-o FILE.grasps]\n"
    "\n"
    "Writes every triple i < j < k of the sampled contacts (C(n,3) grasps, 1,313,400\n"
    "for n = 200), in lexicographic order, as .grasps lines (13 tokens, exact),\n"
    "streamed: nothing is held in memory but the contacts.\n";

const char* const kFamiliesHelp =
    "usage: fcstudy corpus families\n"
    "\n"
    "Lists the corpus families of `fcstudy corpus gen`, `fcstudy fuzz` and\n"
    "`fcstudy sweep`: name and what the family stresses. Every family is exact\n"
    "by construction: its degeneracy holds in rationals, not approximately.\n";

const char* const kGenHelp =
    "usage: fcstudy corpus gen --family F[,F...] [--n 1000] [--seed 1] [--expected] [-o FILE.grasps]\n"
    "\n"
    "Writes n grasps of each family listed (`all` = every family; near:K moves\n"
    "by exactly 2^-K) as .grasps lines, every number exact. Grasp i of a family\n"
    "depends only on (family, seed, i), the same grasps `fcstudy fuzz` tests.\n"
    "  --expected  append each grasp's exact verdict (hull-exact), making the\n"
    "              file a regression corpus\n"
    "Families (see `fcstudy corpus families`): infinity, collinear, copunctual,\n"
    "boundary, near, near:K, scaled, generic.\n";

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

// Parses the options of sample/triples; returns -1 to go on, else an exit status.
int parse_sample_args(const Args& args, const char* me, const char* help, int min_n, SampleArgs& out) {
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(help, stdout);
      return kExitOk;
    }
    if (a != "--object" && a != "--n" && a != "--seed" && a != "--mu" && a != "-o" && a != "--output") {
      std::fprintf(stderr, "%s: unknown option '%s' (see --help)\n", me, a.c_str());
      return kExitBadInput;
    }
    if (i + 1 >= args.size()) {
      std::fprintf(stderr, "%s: %s needs a value (see --help)\n", me, a.c_str());
      return kExitBadInput;
    }
    const std::string& v = args[++i];
    long long x = 0;
    if (a == "--object") {
      out.object = find_test_object(v);
      if (!out.object) {
        std::fprintf(stderr, "%s: unknown object '%s' (known: %s; a letter or the short name also works)\n", me,
                     v.c_str(), known_objects().c_str());
        return kExitBadInput;
      }
    } else if (a == "--n") {
      if (!parse_count(v, min_n, 1000000, x)) {
        std::fprintf(stderr, "%s: bad value '%s' for --n: an integer from %d to 1000000\n", me, v.c_str(), min_n);
        return kExitBadInput;
      }
      out.n = static_cast<int>(x);
    } else if (a == "--seed") {
      if (!parse_count(v, 0, 0x7fffffffffffffffLL, x)) {
        std::fprintf(stderr, "%s: bad value '%s' for --seed: a non-negative integer\n", me, v.c_str());
        return kExitBadInput;
      }
      out.seed = static_cast<std::uint64_t>(x);
    } else if (a == "--mu") {
      std::string why;
      const auto q = parse_rational(v, &why);
      if (!q || *q <= 0) {
        std::fprintf(stderr, "%s: bad value '%s' for --mu: %s\n", me, v.c_str(),
                     q ? "a friction coefficient must be > 0" : why.c_str());
        return kExitBadInput;
      }
      out.mu = *q;
    } else {
      if (v.empty()) {
        std::fprintf(stderr, "%s: empty file name for %s\n", me, a.c_str());
        return kExitBadInput;
      }
      out.output = v;
    }
  }
  if (!out.object) {
    std::fprintf(stderr, "%s: --object NAME is required (known: %s)\n", me, known_objects().c_str());
    return kExitBadInput;
  }
  return -1;
}

// stdout or a file; reports a failure to open.
struct Output {
  std::unique_ptr<std::ofstream> file;
  std::ostream* out = &std::cout;
  std::string name = "stdout";

  bool open(const std::string& path, const char* me) {
    if (path.empty() || path == "-") return true;
    file = std::make_unique<std::ofstream>(path, std::ios::binary);
    if (!*file) {
      std::fprintf(stderr, "%s: cannot write %s\n", me, path.c_str());
      return false;
    }
    out = file.get();
    name = path;
    return true;
  }
  bool finish(const char* me) {
    out->flush();
    if (file) file->close();
    if ((file && !*file) || (!file && !*out)) {
      std::fprintf(stderr, "%s: error writing %s\n", me, name.c_str());
      return false;
    }
    return true;
  }
};

std::string header_line(const SampleArgs& s, const char* what) {
  return std::string("fcstudy corpus ") + what + ": object " + s.object->name + ", seed " + std::to_string(s.seed) +
         ", n " + std::to_string(s.n) + ", mu " + format_rational(s.mu) + " (" + s.mu.get_str() + ")";
}

// For a subcommand without options: -1 to go on, else the exit status
// (--help printed, or an argument refused).
int no_options(const Args& args, const char* me, const char* help) {
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::fputs(help, stdout);
      return kExitOk;
    }
    std::fprintf(stderr, "%s: unexpected argument '%s' (see --help)\n", me, args[i].c_str());
    return kExitBadInput;
  }
  return -1;
}

int objects_command(const Args& args) {
  if (const int status = no_options(args, "fcstudy corpus objects", kObjectsHelp); status >= 0) return status;
  std::printf("%-16s %9s  %s\n", "name", "diameter", "description");
  for (const TestObject& o : test_objects())
    std::printf("%-16s %9.2f  %s\n", o.name.c_str(), extent(o).diameter, o.description.c_str());
  return kExitOk;
}

int sample_command(const Args& args) {
  const char* me = "fcstudy corpus sample";
  SampleArgs s;
  if (const int status = parse_sample_args(args, me, kSampleHelp, 1, s); status >= 0) return status;
  const std::vector<Contact> contacts = sample_contacts(*s.object, s.n, s.seed, s.mu);
  Output out;
  if (!out.open(s.output, me)) return kExitFailure;
  *out.out << "# " << header_line(s, "sample") << "\n# x y nx ny (point, inward normal; exact numbers)\n";
  for (const Contact& c : contacts)
    *out.out << format_rational(c.x) << ' ' << format_rational(c.y) << ' ' << format_rational(c.nx) << ' '
             << format_rational(c.ny) << '\n';
  return out.finish(me) ? kExitOk : kExitFailure;
}

int triples_command(const Args& args) {
  const char* me = "fcstudy corpus triples";
  SampleArgs s;
  if (const int status = parse_sample_args(args, me, kTriplesHelp, 3, s); status >= 0) return status;
  const std::vector<Contact> contacts = sample_contacts(*s.object, s.n, s.seed, s.mu);
  Output out;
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
  return out.finish(me) ? kExitOk : kExitFailure;
}

int families_command(const Args& args) {
  if (const int status = no_options(args, "fcstudy corpus families", kFamiliesHelp); status >= 0) return status;
  for (const FamilyInfo& f : corpus_families()) std::printf("%-11s %s\n", f.name.c_str(), f.stresses.c_str());
  std::printf("%-11s %s\n", "near:K", "as near, every move exactly 2^-K relative (K from 1 to 1000)");
  return kExitOk;
}

int gen_command(const Args& args) {
  const char* me = "fcstudy corpus gen";
  std::vector<FamilySpec> families;
  long long n = 1000, seed = 1;
  bool expected = false;
  std::string output;
  OptionReader o(args, 1, me);
  while (o.next({"--expected"}, {"--family", "--n", "--seed", "-o", "--output"})) {
    std::string why;
    if (o.help()) {
      std::fputs(kGenHelp, stdout);
      return kExitOk;
    } else if (o.is("--expected")) {
      expected = true;
    } else if (o.is("--family")) {
      const auto list = parse_family_list(o.value(), &why);
      if (!list) return o.usage_error(why);
      families = *list;
    } else if (o.is("--n")) {
      if (!parse_count(o.value(), 1, 100000000, n)) return o.bad_value("an integer from 1 to 100000000");
    } else if (o.is("--seed")) {
      if (!parse_count(o.value(), 0, 0x7fffffffffffffffLL, seed)) return o.bad_value("a non-negative integer");
    } else {
      if (o.value().empty()) return o.usage_error("empty file name for " + o.name());
      output = o.value();
    }
  }
  if (o.failed()) return kExitBadInput;
  if (families.empty()) {
    std::fprintf(stderr, "%s: --family F is required (see `fcstudy corpus families`)\n", me);
    return kExitBadInput;
  }
  std::unique_ptr<Classifier> reference;
  if (expected) reference = std::make_unique<Classifier>("hull-exact", PrecisionChoice{PrecisionChoice::Kind::Exact});
  Output out;
  if (!out.open(output, me)) return kExitFailure;
  const std::uint64_t total = static_cast<std::uint64_t>(n) * families.size();
  Progress progress("corpus gen", total);
  std::uint64_t done = 0;
  for (const FamilySpec& f : families) {
    *out.out << "# fcstudy corpus gen: family " << f.name() << ", seed " << seed << ", grasps 0.." << n - 1
             << (expected ? ", expected verdict from hull-exact" : "") << '\n';
    for (long long i = 0; i < n; ++i) {
      Grasp g = corpus_grasp(f, static_cast<std::uint64_t>(seed), static_cast<std::uint64_t>(i));
      if (reference) g.expected = reference->classify(g) == Verdict::ForceClosure;
      write_grasp_line(*out.out, g);
      if ((++done & 0xff) == 0) progress.update(done);
    }
  }
  progress.update(total);
  return out.finish(me) ? kExitOk : kExitFailure;
}

}  // namespace

int corpus_command(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kHelp, args.empty() ? stderr : stdout);
    return args.empty() ? kExitBadInput : kExitOk;
  }
  const std::string& sub = args[0];
  if (sub == "objects") return objects_command(args);
  if (sub == "sample") return sample_command(args);
  if (sub == "triples") return triples_command(args);
  if (sub == "families") return families_command(args);
  if (sub == "gen") return gen_command(args);
  std::fprintf(stderr, "fcstudy corpus: unknown subcommand '%s' (objects, sample, triples, families, gen; see --help)\n",
               sub.c_str());
  return kExitBadInput;
}

}  // namespace fc::cli
