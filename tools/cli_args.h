// Strict argument values for the ffconform command line: every value is checked when it is read, and
// a bad one is a usage error (exit 2) that names the flag, the value and what would be valid.
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "harness/play/backend_spec.h"

namespace ff::cli {

// A whole number in [lo, hi] ("-j abc", "-j 0" are errors).
CLI::Validator whole_number(const std::string& what, long lo, long hi);
// A finite number of seconds in (0, hi] ("--timeout abc", "nan", "inf", "-1" are errors).
CLI::Validator seconds(double hi);
// One backend spelling (backend_spellings()), with a did-you-mean.
CLI::Validator backend_name();
// One tier name, with a did-you-mean.
CLI::Validator tier_name_check();
// A file or folder that exists.
CLI::Validator existing_path();

// "I/N" with 0 <= I < N <= 10^6, both plain decimal numbers; throws CLI::ValidationError.
void parse_shard(const std::string& text, const std::string& origin, int& index, int& count);

// Adds " did you mean ...?" to CLI11's "unexpected argument" and "unknown subcommand" errors, from
// the options and subcommands of the app the user was in.
std::string explain(const CLI::App& root, const CLI::ParseError& e);

// Parses argv; on --help/--version prints and returns 0, on a usage error prints the error with its
// hint and returns 2, else returns -1 (go on).
int parse_or_exit(CLI::App& app, int argc, char** argv);

}  // namespace ff::cli
