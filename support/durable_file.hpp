// Writes that survive a crash or a kill at any moment: a file replaced
// atomically (a temporary in the same directory, fsync, rename over the
// name), so a reader sees the old content or the complete new one; and an
// append that is on disk (fsync) when it returns. Used by the verdict cache
// and by the fuzz campaigns' checkpoints and finding files.
#pragma once

#include <string>

namespace fc {

// Replaces `path` with `content`, creating missing parent directories.
// Throws std::runtime_error naming the file and the reason.
void write_file_atomically(const std::string& path, const std::string& content);

// Appends `content` to `path` (created if missing) and fsyncs it.
// Throws std::runtime_error naming the file and the reason.
void append_durably(const std::string& path, const std::string& content);

}  // namespace fc
