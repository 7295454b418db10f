#pragma once
// Numeric command-line input: every floating-point option of every command must be a finite
// number (nan, inf and overflowing values such as 1e400 are refused with the option's name),
// and the sign checks give short messages instead of CLI11's range text with a 309-digit
// bound. Applied once to the whole command tree by check_numeric_options().
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace ahtsim::cli {

/// `text` as a double when all of it is one finite number, else nullopt.
std::optional<double> parse_finite(const std::string& text);

/// Adds the finite-number check to every floating-point option of `app` and its
/// subcommands, and replaces CLI11's PositiveNumber / NonNegativeNumber checks on them with
/// ones whose messages name the value and the rule.
void check_numeric_options(CLI::App& app);

}  // namespace ahtsim::cli
