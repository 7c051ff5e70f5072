#include "plots.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "process.hpp"

#ifndef SNBV_PLOT_PYTHON
#define SNBV_PLOT_PYTHON ""
#endif
#ifndef SNBV_TOOLS_DIR
#define SNBV_TOOLS_DIR "tools"
#endif

namespace {
constexpr int kExitNoMatplotlib = 3;  // the scripts' status when matplotlib is missing
}

bool runPlotScript(const std::string& script, const std::vector<std::string>& args,
                   const std::string& log_path) {
  const char* env = std::getenv("SNBV_PYTHON");
  const std::string python = env != nullptr && *env != '\0' ? env : SNBV_PLOT_PYTHON;
  if (python.empty()) {
    std::fprintf(stderr,
                 "snbv_sil: no plots: no python3 with matplotlib was found when the build was configured "
                 "(apt-get install python3-matplotlib, then re-run cmake)\n");
    return false;
  }
  const std::filesystem::path path = std::filesystem::path(SNBV_TOOLS_DIR) / script;
  if (!std::filesystem::exists(path)) {
    std::fprintf(stderr, "snbv_sil: no plots: %s not found\n", path.c_str());
    return false;
  }
  std::vector<std::string> argv{python, path.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string error;
  const pid_t pid = spawnChild(argv, log_path, &error);
  int code = 0;
  if (pid < 0 || waitChild(pid, &code) < 0) {
    std::fprintf(stderr, "snbv_sil: no plots: cannot run %s: %s\n", python.c_str(), error.c_str());
    return false;
  }
  if (code == kExitNoMatplotlib) {
    std::fprintf(stderr, "snbv_sil: no plots: %s has no matplotlib (apt-get install python3-matplotlib)\n",
                 python.c_str());
  } else if (code != 0) {
    std::fprintf(stderr, "snbv_sil: %s failed (exit %d)%s%s\n", script.c_str(), code,
                 log_path.empty() ? "" : ", see ", log_path.c_str());
  }
  return code == 0;
}
