// Validators for lightlab's option values, so that every option reports a bad value the same
// way: exit status 2, the option's name, what was given and what is valid ("--row: -5 is out of
// range: expected an integer in [0, 16383]"), a suggestion for a likely typo of a choice.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace lightlab::cli {

/// One of `choices`, in any case: `Phong`, `PHONG` become `phong` (register it with
/// ->transform(), which lets a validator rewrite the value; ->check() would not). Anything else:
/// `"gouraurd" is not a shading model (did you mean "gouraud"?)`, with `what` = "a shading
/// model", or `(expected one of "flat", "interpolated", ...)` when nothing is close.
CLI::Validator choiceOf(std::vector<std::string> choices, std::string what);

/// A decimal integer in [lo, hi]; anything else: `"abc" is not an integer` or
/// `-5 is out of range: expected an integer in [lo, hi]`.
CLI::Validator integerIn(long lo, long hi);

/// WIDTHxHEIGHT with each in [1, kMaxSize]: the pair, or nullopt and why not in *why.
std::optional<std::pair<int, int>> parseSize(std::string_view text, std::string* why = nullptr);

/// --size's validator (parseSize).
CLI::Validator imageSize();

/// The name in `names` closest to `given` (a likely typo), or "" if none is close.
std::string closestChoice(std::string_view given, const std::vector<std::string>& names);

}  // namespace lightlab::cli
