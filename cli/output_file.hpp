// Where a corpus command writes: a file (replaced) or standard output ("" or
// "-"), with one message on stderr naming the command and the file when it
// cannot be opened or written.
#pragma once

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace fc::cli {

struct OutputFile {
  std::unique_ptr<std::ofstream> file;
  std::ostream* out = &std::cout;
  std::string name = "stdout";

  bool open(const std::string& path, const char* me) {
    if (path.empty() || path == "-") return true;
    file = std::make_unique<std::ofstream>(path, std::ios::binary);
    if (!*file) {
      std::fprintf(stderr, "%s: cannot write %s\n", me, path.c_str());
      return false;
    }
    out = file.get();
    name = path;
    return true;
  }
  bool finish(const char* me) {
    out->flush();
    if (file) file->close();
    if ((file && !*file) || (!file && !*out)) {
      std::fprintf(stderr, "%s: error writing %s\n", me, name.c_str());
      return false;
    }
    return true;
  }
};

}  // namespace fc::cli
