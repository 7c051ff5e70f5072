#pragma once
// The plot scripts (tools/plot_mission.py, tools/plot_compare.py) run from snbv_sil with the
// python3 that has matplotlib (found at configure time; SNBV_PYTHON overrides it).

#include <string>
#include <vector>

/// Runs tools/<script> with `args`, its output to `log_path` (empty: to ours). Returns true
/// when it wrote its plots; otherwise prints one line saying why not (no python with
/// matplotlib, script missing, script failed) to stderr. Blocks until the script ends.
bool runPlotScript(const std::string& script, const std::vector<std::string>& args,
                   const std::string& log_path);
