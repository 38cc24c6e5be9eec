// fcstudy kernels: the catalogue of force-closure tests, as text or CSV.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "kernels/registry.hpp"
#include "support/csv.hpp"

namespace fc::cli {

namespace {

int list_kernels(bool csv) {
  if (csv) {
    write_csv_row(std::cout, {"name", "precisions", "source", "summary", "blind_spot"});
    for (const KernelInfo& k : kernel_catalog())
      write_csv_row(std::cout, {k.name, precision_list(k), k.source, k.summary, k.blind_spot});
    std::cout.flush();
    return std::cout ? kExitOk : kExitFailure;
  }
  for (const KernelInfo& k : kernel_catalog()) {
    std::printf("%-11s %s\n", k.name.c_str(), k.summary.c_str());
    std::printf("%-11s   from:       %s\n", "", k.source.c_str());
    std::printf("%-11s   precisions: %s\n", "", precision_list(k).c_str());
    if (!k.blind_spot.empty()) std::printf("%-11s   limits:     %s\n", "", k.blind_spot.c_str());
  }
  return kExitOk;
}

}  // namespace

void add_kernels_command(CommandLine& cli) {
  CLI::App* app = cli.add_command(cli.root(), "kernels", "list the force-closure tests, their sources and precisions",
                                  "Lists every force-closure kernel: name, what it does, where it comes from,\n"
                                  "the precisions it runs in and what it cannot distinguish.");
  auto csv = std::make_shared<bool>(false);
  app->add_flag("--csv", *csv,
                "one machine-readable row a kernel (name,precisions,source,summary,blind_spot;\n"
                "RFC 4180 quoting) instead of the text listing");
  cli.on_run(app, [csv] { return list_kernels(*csv); });
}

}  // namespace fc::cli
