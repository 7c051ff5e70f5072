#pragma once
/// The command line of every snbv binary: CLI11 (Debian's libcli11-dev) with one exit
/// status and one message form for a bad command line, so `--seed abc`, `--duration 5s`,
/// an unknown flag or a missing value all stop the program the same way:
///   <program>: <what is wrong> (try --help)        on stderr, exit status 64 (EX_USAGE)
/// Only executables include this (CLI11 is a heavy header; no library does).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace snbv::cli {

inline constexpr int kExitUsage = 64;  ///< EX_USAGE of sysexits.h

/// Accepts exactly a finite decimal number in [lo, hi] (not "nan", "inf", "5s" or "");
/// its message says `must be a number in [lo, hi]` and the unit when one is given.
[[nodiscard]] CLI::Validator finiteIn(double lo, double hi, const std::string& unit = "");

/// Parses argv[1..argc) into `app` (argv[0] is the program, or the subcommand word when a
/// binary hands its commands their own parser). std::nullopt: go on; otherwise the exit
/// status, with the message printed as above. Where `app` keeps CLI11's help flag, --help
/// prints CLI11's help on stdout and gives 0; the binaries with their own help text remove
/// that flag (set_help_flag()) and print theirs.
[[nodiscard]] std::optional<int> parse(CLI::App& app, int argc, const char* const* argv);

/// The same for a binary with its own help text: CLI11's help flag is replaced by
/// -h/--help, which calls `print_help` (stdout) and gives 0; with `version_of`, --version
/// prints printVersion(version_of) and gives 0.
[[nodiscard]] std::optional<int> parse(CLI::App& app, int argc, const char* const* argv, void (*print_help)(),
                                       const char* version_of = nullptr);

/// Prints "<program>: <what> (try --help)" on stderr; returns kExitUsage.
int usage(const std::string& program, const std::string& what);

}  // namespace snbv::cli
