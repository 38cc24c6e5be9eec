// Helpers shared by the tests: the seed every randomized test prints and lets
// FC_TEST_SEED override, small constructors for exact grasps, a scratch
// directory, and the reader's verdict on a grasp as written.
#pragma once

#include <catch2/catch.hpp>
#include <gmpxx.h>

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "corpus/grasp.hpp"
#include "corpus/grasps_io.hpp"

namespace fc::test {

inline std::uint64_t seed(std::uint64_t fallback) {
  if (const char* s = std::getenv("FC_TEST_SEED")) return std::strtoull(s, nullptr, 10);
  return fallback;
}

inline mpq_class q(const char* text) { return mpq_class(text); }  // "3/4", "-2"

inline Contact contact(mpq_class x, mpq_class y, mpq_class nx, mpq_class ny, mpq_class mu) {
  return Contact::with_normal(std::move(x), std::move(y), std::move(nx), std::move(ny), std::move(mu));
}

inline Grasp grasp(Contact a, Contact b, Contact c) {
  Grasp g;
  g.contacts = {std::move(a), std::move(b), std::move(c)};
  return g;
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

// Whether the .grasps reader accepts the line write_grasp_line writes for g.
inline bool reader_accepts(const Grasp& g) {
  std::ostringstream line;
  write_grasp_line(line, g);
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return parse_grasp_line(text).has_value();
}

}  // namespace fc::test
