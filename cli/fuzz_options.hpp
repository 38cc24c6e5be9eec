// The options `fcstudy fuzz` and `fcstudy fuzz report` share for choosing a
// dimension: --dim 2|3|n, and kernel and family names that are checked while
// parsing against both dimensions' names (so a typo is refused at once, as
// everywhere) and against the chosen dimension once every option is read
// (for --dim may come after them): resolve_fuzz_dimension.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "fuzz/campaign_dimension.hpp"

namespace fc::cli {

CLI::Option* add_dimension(CLI::App& app, Dimension& into);
// A kernel of either catalogue (planar kernels, or `fcstudy kernels`' 3D ones).
CLI::Option* add_fuzz_kernel(CLI::App& app, const std::string& names, std::string& into, const std::string& help);
CLI::Option* add_fuzz_kernel_list(CLI::App& app, const std::string& names, std::vector<std::string>& into,
                                  const std::string& help);
// A family list either dimension reads, kept as text until the dimension is known.
CLI::Option* add_fuzz_families(CLI::App& app, const std::string& names, std::string& into, const std::string& help);

// --contacts LO,HI: the N range of an N-contact campaign (--dim n).
CLI::Option* add_contacts_range(CLI::App& app, CampaignOptions& into);

// The families of `text` in dimension d (empty text: empty list), and the
// kernels named in the chosen dimension; false with `why` ("--family: ...")
// if either does not belong to it.
bool resolve_fuzz_names(const CampaignDimension& d, const std::string& families_text,
                        std::vector<std::string>& families, const std::vector<std::string>& kernels,
                        std::string& why);

}  // namespace fc::cli
