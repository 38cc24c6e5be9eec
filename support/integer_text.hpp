// Integers from text, strictly: every character a decimal digit (a leading
// '-' only for signed types), no spaces, no '+', no overflow. The one integer
// parser of the library, so that every count, index and exponent it reads is
// refused alike ("5x", "-1" for a count, "" and "99999999999999999999" are
// not numbers); std::from_chars underneath, never strtoull or stoi.
#pragma once

#include <charconv>
#include <optional>
#include <string_view>
#include <type_traits>

namespace fc {

template <class Int>
std::optional<Int> parse_integer(std::string_view text) {
  static_assert(std::is_integral_v<Int>, "integers only");
  if (text.empty() || text[0] == '+') return std::nullopt;
  if constexpr (std::is_unsigned_v<Int>) {
    if (text[0] == '-') return std::nullopt;
  }
  Int v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 10);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace fc
