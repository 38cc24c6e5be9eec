#include "support/output_dir.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "support/durable_file.hpp"

namespace fc {

OutputDir::OutputDir(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  // create_directories reports no error for an existing directory, but
  // neither for an existing file of that name: check what is there.
  if (!ec && !std::filesystem::is_directory(dir_, ec) && !ec) ec = std::make_error_code(std::errc::not_a_directory);
  if (ec) throw std::runtime_error("cannot create " + dir_ + ": " + ec.message());
}

std::string OutputDir::path(const std::string& name) const { return (std::filesystem::path(dir_) / name).string(); }

std::string OutputDir::write(const std::string& name, const std::string& content) {
  std::string p = path(name);
  write_file_atomically(p, content);
  written_.push_back(p);
  return p;
}

}  // namespace fc
