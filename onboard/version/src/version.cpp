#include "snbv/version/version.hpp"

#include <cstdio>

namespace snbv {

void printVersion(const char* program) noexcept {
  std::printf("%s %s (git %s)\n", program, projectVersion(), gitRevision());
}

}  // namespace snbv
