#pragma once
/// What a test needs to know of the build it runs in: the sanitizers make the code under test
/// several times slower, so tests scale their waits and budgets (never their checks) by a
/// factor they choose from these. And reading a whole file for an assertion's message.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace snbv::testing {

#if defined(__SANITIZE_THREAD__)
inline constexpr bool kThreadSanitizer = true;
#else
inline constexpr bool kThreadSanitizer = false;
#endif
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif

/// The factor of a test's waits: `tsan` under ThreadSanitizer, `asan` under AddressSanitizer, else 1.
constexpr double slowdown(double tsan, double asan) {
  return kThreadSanitizer ? tsan : kAddressSanitizer ? asan : 1.0;
}

/// The file's text ("" if it cannot be read).
inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace snbv::testing
