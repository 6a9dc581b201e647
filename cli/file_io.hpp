// The tool's file handling: reading a script, and writing an image so that a
// failure never leaves a partial file nor clobbers the previous one.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace glim::cli {

/// The whole file, or standard input for "-". On failure, `error` says why.
std::optional<std::string> read_text(const std::string& path, std::string& error);

/// Writes `bytes` to a temporary file beside `path`, flushes it, then renames
/// it over `path`. Refuses to overwrite `input_path` (the scene itself).
bool write_atomically(const std::string& path, const std::vector<unsigned char>& bytes,
                      const std::string& input_path, std::string& error);

}  // namespace glim::cli
