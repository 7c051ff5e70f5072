#include "snbv/version/cli.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "snbv/version/version.hpp"

namespace snbv::cli {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

CLI::Validator finiteIn(double lo, double hi, const std::string& unit) {
  const std::string range = "[" + number(lo) + ", " + number(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool whole = !text.empty() && end == text.c_str() + text.size();
        if (!whole || !std::isfinite(v) || v < lo || v > hi) return "must be a number in " + range;
        return {};
      },
      "NUMBER in " + range);
}

std::optional<int> parse(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {  // CLI11's own help flag, where a command keeps it
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    return usage(app.get_name(), e.what());
  }
  return std::nullopt;
}

std::optional<int> parse(CLI::App& app, int argc, const char* const* argv, void (*print_help)(),
                         const char* version_of) {
  bool help = false;
  bool version = false;
  app.set_help_flag();
  app.add_flag("-h,--help", help);
  if (version_of != nullptr) app.add_flag("--version", version);
  if (auto status = parse(app, argc, argv)) return status;
  if (help) {
    print_help();
    return 0;
  }
  if (version) {
    printVersion(version_of);
    return 0;
  }
  return std::nullopt;
}

int usage(const std::string& program, const std::string& what) {
  std::fprintf(stderr, "%s: %s (try --help)\n", program.c_str(), what.c_str());
  return kExitUsage;
}

}  // namespace snbv::cli
