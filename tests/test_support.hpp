// Helpers shared by the tests: the seed every randomized test prints and lets
// FC_TEST_SEED override, small constructors for exact grasps (from rationals
// or from their text), a predicate on grasps, a scratch directory, a whole
// file as a string, and the reader's verdict on a grasp as written.
#pragma once

#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "corpus/grasp.hpp"
#include "corpus/grasps_io.hpp"
#include "support/integer_text.hpp"

namespace fc::test {

inline std::uint64_t seed(std::uint64_t fallback) {
  if (const char* s = std::getenv("FC_TEST_SEED")) return fc::parse_integer<std::uint64_t>(s).value_or(fallback);
  return fallback;
}

// A rational from its text ("3/4", "-2"), canonical: GMP's arithmetic and ==
// assume lowest terms, and a hand-written "2/4" would otherwise break them.
inline mpq_class q(const char* text) {
  mpq_class r(text);
  r.canonicalize();
  return r;
}

// A contact with inward normal (nx, ny) and friction mu, from rationals.
inline Contact contact(mpq_class x, mpq_class y, mpq_class nx, mpq_class ny, mpq_class mu) {
  return Contact::with_normal(std::move(x), std::move(y), std::move(nx), std::move(ny), std::move(mu));
}

// A contact with inward normal (nx, ny) and friction mu, every number as text
// ("660/13"): how the hand-built grasps of the kernel tests are written.
inline Contact normal(const char* x, const char* y, const char* nx, const char* ny, const char* mu) {
  return contact(q(x), q(y), q(nx), q(ny), q(mu));
}

// A contact given by its cone's edge directions (lx, ly) and (rx, ry), as text.
inline Contact cone(const char* x, const char* y, const char* lx, const char* ly, const char* rx, const char* ry) {
  return Contact::with_cone(q(x), q(y), q(lx), q(ly), q(rx), q(ry));
}

// The grasp of three contacts, in this order.
inline Grasp grasp(Contact a, Contact b, Contact c) {
  Grasp g;
  g.contacts = {std::move(a), std::move(b), std::move(c)};
  return g;
}

// All three contacts at one point, compared by value: the generators may hand
// out rationals that are not canonical (e.g. 6/4), for which == is wrong.
inline bool co_punctual(const Grasp& g) {
  auto same = [](const mpq_class& a, const mpq_class& b) {
    const mpq_class d = a - b;
    return sgn(d) == 0;
  };
  const auto& c = g.contacts;
  return same(c[0].x, c[1].x) && same(c[0].y, c[1].y) && same(c[0].x, c[2].x) && same(c[0].y, c[2].y);
}

// A fresh directory under the system temp dir, removed at scope exit.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag = "test") {
    static int counter = 0;
    path = std::filesystem::temp_directory_path() /
           ("fcstudy_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string sub(const std::string& name) const { return (path / name).string(); }
};

// The bytes of a file ("" if it cannot be read: the checks that follow fail).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Whether the .grasps reader accepts the line write_grasp_line writes for g.
inline bool reader_accepts(const Grasp& g) {
  std::ostringstream line;
  write_grasp_line(line, g);
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return parse_grasp_line(text).has_value();
}

// The files of the regression corpus (corpus/regression) with this extension
// (".grasps", ".grasps3"), sorted, so every test walks them in one order.
inline std::vector<std::string> regression_files(const std::string& extension) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(FC_REGRESSION_DIR))
    if (e.path().extension() == extension) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace fc::test
