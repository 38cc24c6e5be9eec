// The directory a writer fills with its files (the study's tables and
// figures, the sweep's, the fuzz report's, a campaign's summaries): created
// with its parents when the OutputDir is made, each file replaced atomically
// (support/durable_file.hpp), so that a reader never sees half a file and an
// error always names the path that failed.
#pragma once

#include <string>
#include <vector>

namespace fc {

class OutputDir {
 public:
  // Creates `dir` and its missing parents; throws std::runtime_error
  // "cannot create DIR: reason".
  explicit OutputDir(std::string dir);

  const std::string& dir() const { return dir_; }
  // dir/name, without writing anything.
  std::string path(const std::string& name) const;
  // Replaces dir/name with `content` and returns its path, also kept in
  // written(); throws std::runtime_error "cannot write PATH: reason".
  std::string write(const std::string& name, const std::string& content);
  // Every path written, in order.
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::string dir_;
  std::vector<std::string> written_;
};

}  // namespace fc
