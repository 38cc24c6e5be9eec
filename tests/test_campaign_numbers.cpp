// The checkpoint's two real numbers (zc_epsilon, seconds) read back as the
// very doubles written, through the shared exact-number parser
// (corpus/rational_text.hpp) and round-to-nearest, never strtod; a token
// that is no number is refused with the checkpoint's name.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fuzz/campaign_state.hpp"

namespace {

fc::CampaignState state_with(double epsilon, double seconds) {
  fc::CampaignConfig c;
  c.families = {"generic"};
  c.options.zc_epsilon = epsilon;
  fc::CampaignState s = fc::CampaignState::start(c);
  s.seconds = seconds;
  return s;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a checkpoint's zc_epsilon and seconds read back exactly", "[fuzz][campaign]") {
  const double denormal = std::numeric_limits<double>::denorm_min();
  const double values[] = {1e-6, 0.1 + 0.2, denormal, 3 * denormal, std::numeric_limits<double>::max(),
                           std::nextafter(1.0, 2.0), 12345.678901234567, 0.0, 1.0 / 3};
  for (const double eps : values)
    for (const double secs : {0.0, eps, 86400.25}) {
      INFO("zc_epsilon " << eps << ", seconds " << secs);
      const fc::CampaignState back = fc::parse_state(fc::format_state(state_with(eps, secs)), "checkpoint");
      CHECK(back.config.options.zc_epsilon == eps);
      CHECK(std::signbit(back.config.options.zc_epsilon) == std::signbit(eps));
      CHECK(back.seconds == secs);
    }
  // Hand-written decimals round to nearest: 0.1 is the double nearest to 1/10.
  const std::string text = fc::format_state(state_with(1e-6, 1));
  CHECK(fc::parse_state(replaced(text, "seconds 1\n", "seconds 0.1\n"), "c").seconds == 0.1);
  CHECK(fc::parse_state(replaced(text, "seconds 1\n", "seconds 2.5e3\n"), "c").seconds == 2500.0);
  for (const char* bad : {"nan", "inf", "1e-6x", "0x", "", "1/0"}) {
    INFO("seconds '" << bad << "'");
    CHECK_THROWS_AS(fc::parse_state(replaced(text, "seconds 1\n", std::string("seconds ") + bad + "\n"), "c"),
                    std::runtime_error);
  }
}
