// A comma-separated list of corpus families ("tangent,near:20", or "all"),
// as `--family` takes it for planar and for spatial families alike: each
// item parsed by the family kind's own parser, a family named twice refused.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fc {

// `parse_one(item, why)` gives a Spec or nullopt (with *why set); `all` is
// the list "all" stands for.
template <class Spec, class ParseOne>
std::optional<std::vector<Spec>> parse_family_list_of(std::string_view text, std::string* why,
                                                       const std::vector<Spec>& all, ParseOne parse_one) {
  if (text == "all") return all;
  std::vector<Spec> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = text.substr(start, comma == std::string_view::npos ? comma : comma - start);
    const std::optional<Spec> f = parse_one(item, why);
    if (!f) return std::nullopt;
    for (const Spec& seen : out)
      if (seen == *f) {
        if (why) *why = "family '" + f->name() + "' is listed twice";
        return std::nullopt;
      }
    out.push_back(*f);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace fc
