#pragma once
// Writes files so that a reader never sees a half-written one: the text goes to a
// temporary file beside the target, which is then renamed over it (POSIX rename is atomic
// within a file system).
#include <string>

namespace ahtsim::io {

/// Writes `text` to `path` atomically; throws ahtsim::Error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& text);

/// Creates the folder `path` is to be written into (and its parents) if missing; nothing for
/// a bare file name.
void create_parent_directories(const std::string& path);

/// Reads a whole file; throws ahtsim::Error naming the path when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace ahtsim::io
