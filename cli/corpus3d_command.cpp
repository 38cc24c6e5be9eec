// fcstudy corpus families3 | gen3d: the 3D degenerate families
// (corpus/3d/degenerate_corpus3.hpp), listed, and n grasps of each written as
// a .grasps3 file, optionally with the exact verdict of the independent
// reference (hull-exact) appended to each line.
// fcstudy corpus3d objects | sample | triples: the built-in 3D objects (or a
// user's mesh), contacts sampled on them (.contacts3) and grasps of three of
// those contacts (.grasps3), every number exact.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/output_file.hpp"
#include "cli/progress.hpp"
#include "corpus/3d/builtin_objects3.hpp"
#include "corpus/3d/contact_triples3.hpp"
#include "corpus/3d/contacts3_io.hpp"
#include "corpus/3d/degenerate_corpus3.hpp"
#include "corpus/3d/mesh_file3.hpp"
#include "corpus/3d/surface_sampler3.hpp"
#include "corpus/rational_text.hpp"
#include "support/json_text.hpp"
#include "support/triples.hpp"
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


const char* const kCorpus3dDescription =
    "The built-in 3D objects (six closed meshes of CGAL's example data, Debian package\n"
    "libcgal-demo), or a mesh of your own (OFF, OBJ, STL, PLY; every coordinate exact),\n"
    "the contacts sampled on them and grasps of three of those contacts.";

const char* const kObjectsDescription3 =
    "Lists the built-in 3D objects: name, triangles, vertices and why the study has\n"
    "it. The meshes are found in $FCSTUDY_MESH_DIR, else the build's data/meshes,\n"
    "else the installed share/fcstudy/meshes.";

const char* const kSample3Description =
    "Writes n contacts sampled uniformly by area on the object's surface as a\n"
    ".contacts3 file: a header comment naming object, n and seed, then one\n"
    "`x y z nx ny nz` line per contact (point, exact inward face normal). The same\n"
    "seed gives the same file on every machine.";

const char* const kTriples3Description =
    "Writes grasps of three contacts of a .contacts3 file as .grasps3 lines (circular\n"
    "cones, friction --mu): --n M seeded random triples (each uniform among the\n"
    "C(n,3), drawn independently) or --all, every triple i < j < k in order.";

// The mesh a command works on: a built-in object by name, or a file.
struct MeshChoice {
  std::string object, mesh;
};

int mesh_usage_error(const char* me, const std::string& why) {
  std::fprintf(stderr, "%s: %s\n", me, why.c_str());
  return kExitBadInput;
}

// Loads the chosen mesh; prints the error and returns false when it cannot.
bool load_mesh(const MeshChoice& c, const char* me, TriangleMesh3* mesh, std::string* label) {
  try {
    if (!c.mesh.empty()) {
      *mesh = read_mesh_file(c.mesh);
      *label = "mesh " + c.mesh;
    } else {
      *mesh = load_object3(c.object);
      *label = "object " + c.object;
    }
    return true;
  } catch (const MeshFileError& e) {
    std::fprintf(stderr, "%s: %s\n", me, e.what());
    return false;
  }
}

int objects3_command(bool json) {
  const char* me = "fcstudy corpus3d objects";
  Json list = Json::array();
  if (!json) std::printf("%-10s %9s %9s  %s\n", "name", "triangles", "vertices", "why");
  for (const BuiltinObject3& o : builtin_objects3()) {
    TriangleMesh3 m;
    std::string label;
    if (!load_mesh({o.name, ""}, me, &m, &label)) return kExitBadInput;
    if (json)
      list.push_back({{"name", o.name}, {"file", o.file}, {"triangles", m.triangles.size()},
                      {"vertices", m.vertices.size()}, {"why", o.why}});
    else
      std::printf("%-10s %9zu %9zu  %s\n", o.name.c_str(), m.triangles.size(), m.vertices.size(), o.why.c_str());
  }
  if (json) std::cout << json_text(Json{{"objects", list}});
  return kExitOk;
}

struct Sample3Args {
  MeshChoice choice;
  std::uint64_t n = 400, seed = 1;
  std::string output;
};

int sample3_command(const Sample3Args& a) {
  const char* me = "fcstudy corpus3d sample";
  if (a.choice.object.empty() == a.choice.mesh.empty())
    return mesh_usage_error(me, "give exactly one of --object NAME and --mesh FILE");
  TriangleMesh3 mesh;
  std::string label;
  if (!load_mesh(a.choice, me, &mesh, &label)) return kExitBadInput;
  const std::vector<SurfaceContact3> contacts = sample_contacts(mesh, a.n, a.seed);
  OutputFile out;
  if (!out.open(a.output, me)) return kExitFailure;
  write_contacts3(*out.out, contacts,
                  "fcstudy corpus3d sample: " + label + ", n " + std::to_string(a.n) + ", seed " +
                      std::to_string(a.seed) + "\n" + std::to_string(mesh.triangles.size()) +
                      " triangles, uniform by area; x y z nx ny nz (point, inward normal; exact numbers)");
  return out.finish(me) ? kExitOk : kExitFailure;
}

struct Triples3Args {
  std::string contacts;
  mpq_class mu = mpq_class(1120, 6351);
  std::uint64_t n = 0, seed = 1;
  bool all = false;
  std::string output;
};

int triples3_command(const Triples3Args& a) {
  const char* me = "fcstudy corpus3d triples";
  if (a.all == (a.n != 0)) return mesh_usage_error(me, "give exactly one of --n M and --all");
  const ContactsRead3 r = read_contacts3_file(a.contacts);
  if (!r.ok()) {
    for (const ReadError& e : r.errors) std::fprintf(stderr, "%s: %s\n", me, e.message().c_str());
    return kExitBadInput;
  }
  std::vector<SurfaceContact3> cs;
  for (const Contact3Line& c : r.contacts) cs.push_back(c.contact);
  if (cs.size() < 3)
    return mesh_usage_error(me, a.contacts + ": " + std::to_string(cs.size()) + " contacts (a triple needs 3)");
  OutputFile out;
  if (!out.open(a.output, me)) return kExitFailure;
  const std::uint64_t total = a.all ? choose3(cs.size()) : a.n;
  *out.out << "# fcstudy corpus3d triples: contacts " << a.contacts << " (" << cs.size() << "), mu "
           << format_rational(a.mu) << ", "
           << (a.all ? "all C(" + std::to_string(cs.size()) + ", 3) = " + std::to_string(total) +
                           " triples i < j < k in order"
                     : std::to_string(a.n) + " random triples, seed " + std::to_string(a.seed))
           << '\n';
  Progress progress("corpus3d triples", total);
  std::uint64_t done = 0;
  const auto emit = [&](std::size_t i, std::size_t j, std::size_t k) {
    write_grasp3_line(*out.out, contact_grasp3(cs, i, j, k, a.mu));
    if ((++done & 0xfff) == 0) progress.update(done);
  };
  if (a.all) {
    for_each_triple(cs.size(), emit);
  } else {
    for (std::uint64_t t : random_triple_numbers(cs.size(), a.n, a.seed)) {
      const auto ijk = triple_at(cs.size(), t);
      emit(ijk[0], ijk[1], ijk[2]);
    }
  }
  progress.update(total);
  progress.finish();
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

namespace fc::cli {

void add_corpus3d_command(CommandLine& cli) {
  CLI::App* corpus3d = cli.add_command(cli.root(), "corpus3d", "the 3D objects (meshes): list, sample contacts, triples",
                                       kCorpus3dDescription,
                                       "`fcstudy corpus3d CMD --help` describes one subcommand. Formats: docs/input.md.");

  CLI::App* objects =
      cli.add_command(*corpus3d, "objects", "list the built-in objects: name, triangles, vertices, why",
                      kObjectsDescription3);
  auto json = std::make_shared<bool>(false);
  objects->add_flag("--json", *json, "print the list as JSON");
  cli.on_run(objects, [json] { return objects3_command(*json); });

  CLI::App* sample = cli.add_command(*corpus3d, "sample", "n contacts uniform by area on a mesh, as .contacts3",
                                     kSample3Description);
  auto s = std::make_shared<Sample3Args>();
  add_value(*sample, "--object", "NAME", "a built-in object (see `fcstudy corpus3d objects`)",
            [s](const std::string& text) {
              if (!find_object3(text)) {
                std::string known;
                for (const BuiltinObject3& o : builtin_objects3()) known += (known.empty() ? "" : ", ") + o.name;
                return "unknown object '" + text + "' (known: " + known + ")";
              }
              s->choice.object = text;
              return std::string();
            });
  add_path(*sample, "--mesh", s->choice.mesh, "FILE", "a mesh file instead: .off, .obj, .stl or .ply");
  add_integer(*sample, "--n", s->n, 1, 10000000, "contacts, 1 to 10000000 (default 400)");
  add_seed(*sample, s->seed);
  add_path(*sample, "-o,--output", s->output, "FILE", "output file, - for stdout (default stdout)");
  cli.on_run(sample, [s] { return sample3_command(*s); });

  CLI::App* triples = cli.add_command(*corpus3d, "triples", "grasps of three contacts of a .contacts3 file, as .grasps3",
                                      kTriples3Description);
  auto t = std::make_shared<Triples3Args>();
  add_path(*triples, "--contacts", t->contacts, "FILE", "the .contacts3 file (required)")->required();
  add_positive_rational(*triples, "--mu", t->mu, "friction coefficient, an exact rational > 0 (default 1120/6351)");
  add_integer(*triples, "--n", t->n, 1, 100000000, "random triples, 1 to 100000000");
  add_seed(*triples, t->seed, "triple seed");
  triples->add_flag("--all", t->all, "every triple i < j < k instead");
  add_path(*triples, "-o,--output", t->output, "FILE", "output file, - for stdout (default stdout)");
  cli.on_run(triples, [t] { return triples3_command(*t); });
}

}  // namespace fc::cli
