// The dimension of a campaign's grasps: planar (`.grasps`, the 2D kernels),
// spatial (`.grasps3`, the 3D kernels) or planar with any number of contacts
// (`.grasps` files of `n` lines, the N-contact kernels). One engine runs all
// three; the dimension is part of what a campaign is (its checkpoint names it).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace fc {

// The N-contact campaigns are planar too; their value is only a tag (their
// name is "n", dimension_name).
enum class Dimension { Planar = 2, Spatial = 3, Contacts = 4 };

// 2 or 3; the N-contact campaigns' grasps are planar: 2.
inline int dimension_number(Dimension d) { return d == Dimension::Contacts ? 2 : static_cast<int>(d); }

// What --dim and a checkpoint's `dimension` line say: "2", "3" or "n".
inline std::string dimension_name(Dimension d) {
  return d == Dimension::Contacts ? std::string("n") : std::to_string(static_cast<int>(d));
}

// "2", "3" or "n"; nullopt for anything else.
inline std::optional<Dimension> parse_dimension(std::string_view text) {
  if (text == "2") return Dimension::Planar;
  if (text == "3") return Dimension::Spatial;
  if (text == "n") return Dimension::Contacts;
  return std::nullopt;
}

}  // namespace fc
