// The dimension of a campaign's grasps: planar (`.grasps`, the 2D kernels)
// or spatial (`.grasps3`, the 3D kernels). One engine runs both; the
// dimension is part of what a campaign is (its checkpoint names it).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace fc {

enum class Dimension { Planar = 2, Spatial = 3 };

inline int dimension_number(Dimension d) { return static_cast<int>(d); }

// "2" or "3"; nullopt for anything else.
inline std::optional<Dimension> parse_dimension(std::string_view text) {
  if (text == "2") return Dimension::Planar;
  if (text == "3") return Dimension::Spatial;
  return std::nullopt;
}

}  // namespace fc
