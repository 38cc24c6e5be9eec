#include "cli/fuzz_options.hpp"

#include "cli/options.hpp"
#include "corpus/n/n_grasp.hpp"

namespace fc::cli {

namespace {

bool known_kernel(const std::string& name) {
  for (Dimension d : {Dimension::Planar, Dimension::Spatial, Dimension::Contacts})
    for (const KernelInfo& k : campaign_dimension(d).kernels())
      if (k.name == name) return true;
  return false;
}

std::string names_of(const CampaignDimension& d) {
  std::string s;
  for (const KernelInfo& k : d.kernels()) s += (s.empty() ? "" : ", ") + k.name;
  return s;
}

std::string kernel_refusal(const std::string& name) {
  return "unknown kernel '" + name + "' (planar: " + names_of(planar_campaign_dimension()) +
         "; spatial, --dim 3: " + names_of(spatial_campaign_dimension()) +
         "; N contacts, --dim n: " + names_of(n_contact_campaign_dimension()) + ")";
}

}  // namespace

CLI::Option* add_dimension(CLI::App& app, Dimension& into) {
  return add_value(app, "--dim", "D",
                   "2: planar grasps (.grasps, the planar kernels and families);\n"
                   "3: spatial grasps (.grasps3, the 3D kernels and families of\n"
                   "`fcstudy corpus families3`, hull-exact 3D the reference);\n"
                   "n: planar grasps of N contacts (`n` lines of .grasps files, the\n"
                   "N-contact kernels, ns-n, and families, n-generic, ..., hull-exact\n"
                   "over all the wrenches the reference) (default 2)",
                   [&into](const std::string& text) {
                     const std::optional<Dimension> d = parse_dimension(text);
                     if (!d) return "'" + text + "' is not a dimension (2, 3 or n)";
                     into = *d;
                     return std::string();
                   });
}

CLI::Option* add_fuzz_kernel(CLI::App& app, const std::string& names, std::string& into, const std::string& help) {
  return add_value(app, names, "NAME", help, [&into](const std::string& text) {
    if (!known_kernel(text)) return kernel_refusal(text);
    into = text;
    return std::string();
  });
}

CLI::Option* add_fuzz_kernel_list(CLI::App& app, const std::string& names, std::vector<std::string>& into,
                                  const std::string& help) {
  return add_value(app, names, "LIST", help, [&into](const std::string& text) {
    std::vector<std::string> list = split_commas(text);
    for (const std::string& k : list)
      if (!known_kernel(k)) return kernel_refusal(k);
    into = std::move(list);
    return std::string();
  });
}

CLI::Option* add_fuzz_families(CLI::App& app, const std::string& names, std::string& into, const std::string& help) {
  return add_value(app, names, "LIST", help, [&into](const std::string& text) {
    std::string planar, spatial, contacts;
    if (!planar_campaign_dimension().parse_families(text, &planar) &&
        !spatial_campaign_dimension().parse_families(text, &spatial) &&
        !n_contact_campaign_dimension().parse_families(text, &contacts))
      return planar + "; or, with --dim 3: " + spatial + "; or, with --dim n: " + contacts;
    into = text;
    return std::string();
  });
}

CLI::Option* add_contacts_range(CLI::App& app, CampaignOptions& into) {
  const std::string lo = std::to_string(kMinContactsN), hi = std::to_string(kMaxContactsN);
  return add_value(app, "--contacts", "LO,HI",
                   "--dim n: each grasp's number of contacts N is drawn from LO..HI,\n" + lo + " <= LO <= HI <= " +
                       hi + " (default " + into.contacts_name() + ")",
                   [&into, lo, hi](const std::string& text) {
                     const std::vector<std::string> parts = split_commas(text);
                     std::optional<std::uint64_t> a, b;
                     if (parts.size() == 2) {
                       a = parse_integer(parts[0], kMinContactsN, kMaxContactsN);
                       b = parse_integer(parts[1], kMinContactsN, kMaxContactsN);
                     }
                     if (!a || !b || *a > *b)
                       return "'" + text + "' is not LO,HI with " + lo + " <= LO <= HI <= " + hi;
                     into.min_contacts = static_cast<std::size_t>(*a);
                     into.max_contacts = static_cast<std::size_t>(*b);
                     return std::string();
                   });
}

bool resolve_fuzz_names(const CampaignDimension& d, const std::string& families_text,
                        std::vector<std::string>& families, const std::vector<std::string>& kernels,
                        std::string& why) {
  const std::string dim = dimension_name(d.dimension());
  if (!families_text.empty()) {
    std::string reason;
    const auto parsed = d.parse_families(families_text, &reason);
    if (!parsed) {
      why = "--family: " + reason + " (the " + d.adjective() + " families, --dim " + dim + ")";
      return false;
    }
    families = *parsed;
  }
  for (const std::string& k : kernels) {
    bool found = false;
    for (const KernelInfo& info : d.kernels()) found |= info.name == k;
    if (!found) {
      const char* article = d.adjective()[0] == 'N' ? "an " : "a ";  // "an N-contact kernel"
      why = "kernel '" + k + "' is not " + article + d.adjective() + " kernel (--dim " + dim + ": " + names_of(d) + ")";
      return false;
    }
  }
  return true;
}

}  // namespace fc::cli
