// Validators of numeric command-line flags. CLI11's PositiveNumber lets `nan` through (NaN <= 0
// is false), after which `--sample-time nan` was silently ignored; these reject every
// non-finite value (nan, inf, 1e999) with the flag's name (exit 2).
//
// Integer flags are decimal only: CLI11 2.1 converts integers with strtoll(..., 0), which read
// `--max-samples 0100` as 64 (octal) and `0x7d0` as 2000 (hex). RequireDecimalIntegers puts
// DecimalInteger in front of every integer flag of every command: an optional sign and the
// digits 0-9, read in base 10 (leading zeros are decimal: `0100` is 100); anything else is
// refused with the flag's name (exit 2).
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace ninatune::app {

namespace cli_checks_detail {
inline CLI::Validator FiniteNumber(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& value) -> std::string {
        double number = 0.0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
        if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(number)) {
          return "expected a finite number, found '" + value + "'";
        }
        if (number < 0.0 || (!zero_allowed && number == 0.0)) {
          return std::string("expected a number ") + (zero_allowed ? ">= 0" : "> 0") +
                 ", found " + value;
        }
        return std::string();
      },
      zero_allowed ? "FINITE >= 0" : "FINITE > 0");
}
}  // namespace cli_checks_detail

// A finite number > 0 (periods, steps, tolerances, ratios).
inline CLI::Validator FinitePositive() { return cli_checks_detail::FiniteNumber(false); }
// A finite number >= 0 (a budget where 0 means none).
inline CLI::Validator FiniteNonNegative() { return cli_checks_detail::FiniteNumber(true); }

// A finite number in [lower, upper] (CLI::Range lets `nan` through as well).
inline CLI::Validator FiniteInRange(double lower, double upper) {
  return CLI::Validator(
      [lower, upper](std::string& value) -> std::string {
        double number = 0.0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
        if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(number) ||
            number < lower || number > upper) {
          return "expected a finite number in [" + std::to_string(lower) + ", " +
                 std::to_string(upper) + "], found '" + value + "'";
        }
        return std::string();
      },
      "FINITE in range");
}

// A whole number in [0, 2^64 - 1] written in decimal digits (seeds). CLI11 2.1 read `-1` as
// 2^64 - 1 and `18446744073709551616` (2^64) as 2^64 - 1, silently: another seed than given.
inline CLI::Validator UnsignedInteger() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::uint64_t number = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
        if (value.empty() || error != std::errc() || end != value.data() + value.size()) {
          return "expected a whole number in [0, 18446744073709551615], found '" + value + "'";
        }
        return std::string();
      },
      "UINT64");
}

// Rewrites a whole number in decimal digits (optional + or -, leading zeros allowed) to the
// form CLI11 cannot misread (no leading zeros, no +); refuses anything else (0x10, 1e3, 1.0).
inline CLI::Validator DecimalInteger() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const std::size_t digits = !value.empty() && (value[0] == '+' || value[0] == '-') ? 1 : 0;
        if (digits == value.size() ||
            value.find_first_not_of("0123456789", digits) != std::string::npos) {
          return "expected a whole number in decimal digits (no hex, octal or exponent), "
                 "found '" + value + "'";
        }
        const std::size_t first = value.find_first_not_of('0', digits);
        const std::string sign = value[0] == '-' ? "-" : "";
        value = first == std::string::npos ? "0" : sign + value.substr(first);
        return std::string();
      },
      "");
}

// Applies DecimalInteger, before any other check, to every integer option of `app` and of
// its subcommands (CLI11 names their types INT or UINT).
inline void RequireDecimalIntegers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0) option->transform(DecimalInteger());
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) RequireDecimalIntegers(*sub);
}

}  // namespace ninatune::app
