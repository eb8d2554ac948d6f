#include "options.h"

#include <cctype>
#include <charconv>
#include <string_view>

#include <fmt/format.h>

#include "lightlab/image/image.h"
#include "lightlab/scene/json_reader.h"

namespace lightlab::cli {
namespace {

std::string lowerCase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string quotedList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", n);
  return out;
}

// A decimal integer, all of text; nullopt for anything else (sign allowed).
std::optional<long> parseInteger(std::string_view text) {
  long v = 0;
  const char* begin = text.data();
  if (!text.empty() && text[0] == '+') ++begin;
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace

std::string closestChoice(std::string_view given, const std::vector<std::string>& names) {
  const std::vector<std::string_view> views(names.begin(), names.end());
  const std::string lower = lowerCase(given);
  if (const std::string_view close = closestName(lower, views); !close.empty()) {
    return std::string(close);
  }
  // A unique prefix ("ren" → "render") is a likely abbreviation.
  std::string prefixOf;
  for (const std::string& n : names) {
    if (lower.empty() || !n.starts_with(lower)) continue;
    if (!prefixOf.empty()) return {};
    prefixOf = n;
  }
  return prefixOf;
}

CLI::Validator choiceOf(std::vector<std::string> choices, std::string what) {
  std::string desc = "{";
  for (const std::string& c : choices) desc += (desc.size() > 1 ? "," : "") + c;
  desc += "}";
  return CLI::Validator(
      [choices, what](std::string& value) -> std::string {
        const std::string lower = lowerCase(value);
        for (const std::string& c : choices) {
          if (c == lower) {
            value = c;
            return {};
          }
        }
        const std::string close = closestChoice(value, choices);
        if (!close.empty()) {
          return fmt::format("\"{}\" is not {} (did you mean \"{}\"?)", value, what, close);
        }
        return fmt::format("\"{}\" is not {} (expected one of {})", value, what,
                           quotedList(choices));
      },
      desc);
}

CLI::Validator integerIn(long lo, long hi) {
  return CLI::Validator(
      [lo, hi](std::string& value) -> std::string {
        const std::optional<long> v = parseInteger(value);
        if (!v) {
          return fmt::format("\"{}\" is not an integer: expected an integer in [{}, {}]", value, lo,
                             hi);
        }
        if (*v < lo || *v > hi) {
          return fmt::format("{} is out of range: expected an integer in [{}, {}]", value, lo, hi);
        }
        return {};
      },
      fmt::format("[{}, {}]", lo, hi));
}

std::optional<std::pair<int, int>> parseSize(std::string_view text, std::string* why) {
  auto refuse = [&](std::string reason) -> std::optional<std::pair<int, int>> {
    if (why != nullptr) *why = std::move(reason);
    return std::nullopt;
  };
  const std::size_t x = text.find_first_of("xX");
  auto digits = [](std::string_view v) {
    return !v.empty() && v.find_first_not_of("0123456789") == std::string_view::npos;
  };
  if (x == std::string_view::npos || !digits(text.substr(0, x)) || !digits(text.substr(x + 1))) {
    return refuse(fmt::format("\"{}\" is not a size: expected WIDTHxHEIGHT, e.g. 800x600", text));
  }
  // Each number clamped to a value out of range: "99999999999999" must not wrap.
  auto number = [](std::string_view v) {
    v.remove_prefix(std::min(v.find_first_not_of('0'), v.size()));
    if (v.size() > 6) return Image::kMaxSize + 1;
    int n = 0;
    std::from_chars(v.data(), v.data() + v.size(), n);
    return n;
  };
  const int w = number(text.substr(0, x)), h = number(text.substr(x + 1));
  if (w < 1 || w > Image::kMaxSize || h < 1 || h > Image::kMaxSize) {
    return refuse(fmt::format("{} is out of range: width and height must each be in [1, {}]", text,
                              Image::kMaxSize));
  }
  return std::pair{w, h};
}

CLI::Validator imageSize() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::string why;
        return parseSize(value, &why) ? std::string() : why;
      },
      "");
}

}  // namespace lightlab::cli
