// Command-line options of the teaching tools: render's --terms, --compare,
// --wireframe and --watch, and glim explain's coordinates and --y-down.
#pragma once

#include <functional>
#include <string>

#include "cli/options.hpp"

namespace glim::cli {

enum class TeachOption { not_mine, ok, error };

/// Parses option `name` if it is one of the teaching options; `take_value`
/// fetches its value (after '=' or the next argument) and returns false if
/// there is none. On error, `error` holds the usage message.
TeachOption parse_teach_option(const std::string& name, bool has_inline_value,
                               const std::function<bool(std::string&)>& take_value, Options& o, std::string& error);

/// A positional argument after the scene of glim explain: X, then Y.
bool parse_explain_coordinate(const std::string& arg, Options& o, std::string& error);

/// Checks combinations once every argument is read; false with `error` set.
bool validate_teach_options(const Options& o, std::string& error);

/// Usage lines for glim --help.
const char* teach_usage_text();

}  // namespace glim::cli
