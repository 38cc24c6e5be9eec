// fcstudy kernels: the catalogue of force-closure tests, as text or CSV.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "kernels/3d/registry3.hpp"
#include "kernels/n/registry_n.hpp"
#include "kernels/registry.hpp"
#include "support/csv.hpp"

namespace fc::cli {

namespace {

// Each catalogue with the command that runs its kernels and the grasps it
// takes: the planar three-contact ones (`classify`, .grasps), the spatial
// ones (`classify3d`, .grasps3) and the N-contact ones (`classify`, `n` lines
// of .grasps, and three-contact lines as N = 3). Names recur across
// catalogues (hull-exact, qhull, lp), so a row is named by name, command and
// contacts together.
struct Catalogue {
  const char* command;
  const char* contacts;  // "3" or "N"
  const char* title;
  const std::vector<KernelInfo>& kernels;
};

int list_kernels(bool csv) {
  const Catalogue catalogues[] = {
      {"classify", "3", "Planar three-contact kernels (fcstudy classify, .grasps)", kernel_catalog()},
      {"classify3d", "3", "Spatial three-contact kernels (fcstudy classify3d, .grasps3)", kernel3_catalog()},
      {"classify", "N", "Planar N-contact kernels (fcstudy classify, `n` lines of .grasps; three-contact lines as N = 3)",
       n_kernel_catalog()},
  };
  if (csv) {
    write_csv_row(std::cout, {"name", "precisions", "source", "summary", "blind_spot", "command", "contacts"});
    for (const Catalogue& c : catalogues)
      for (const KernelInfo& k : c.kernels)
        write_csv_row(std::cout,
                      {k.name, precision_list(k), k.source, k.summary, k.blind_spot, c.command, c.contacts});
    std::cout.flush();
    return std::cout ? kExitOk : kExitFailure;
  }
  for (const Catalogue& c : catalogues) {
    std::printf("%s%s\n\n", &c == catalogues ? "" : "\n", c.title);
    for (const KernelInfo& k : c.kernels) {
      std::printf("%-11s %s\n", k.name.c_str(), k.summary.c_str());
      std::printf("%-11s   from:       %s\n", "", k.source.c_str());
      std::printf("%-11s   precisions: %s\n", "", precision_list(k).c_str());
      if (!k.blind_spot.empty()) std::printf("%-11s   limits:     %s\n", "", k.blind_spot.c_str());
    }
  }
  return kExitOk;
}

}  // namespace

void add_kernels_command(CommandLine& cli) {
  CLI::App* app = cli.add_command(cli.root(), "kernels", "list the force-closure tests, their sources and precisions",
                                  "Lists every force-closure kernel, planar (classify) and spatial (classify3d):\n"
                                  "name, what it does, where it comes from, the precisions it runs in and what\n"
                                  "it cannot distinguish.");
  auto csv = std::make_shared<bool>(false);
  app->add_flag("--csv", *csv,
                "one machine-readable row a kernel (name,precisions,source,summary,blind_spot,\n"
                "command: classify or classify3d; RFC 4180 quoting) instead of the text listing");
  cli.on_run(app, [csv] { return list_kernels(*csv); });
}

}  // namespace fc::cli
