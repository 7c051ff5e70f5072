#pragma once
// Child processes of snbv_sil (plot scripts, the missions of `compare`). POSIX only.

#include <sys/types.h>

#include <string>
#include <vector>

/// Starts argv[0] (searched on PATH when it has no '/') with argv. stdout and stderr go to
/// `log_path` (created/truncated) or, when it is empty, stay the caller's. Returns the child's
/// pid, or −1 with `*error` set when it cannot be started (an exec failure shows as exit 127).
[[nodiscard]] pid_t spawnChild(const std::vector<std::string>& argv, const std::string& log_path,
                               std::string* error);

/// Waits for `pid` (−1: any child). Returns the pid that ended and sets `*exit_code` to its
/// exit status, or 128 + signal when a signal ended it. −1 when there is no child to wait for.
pid_t waitChild(pid_t pid, int* exit_code);

/// Path of the running executable (/proc/self/exe), `fallback` when it cannot be read.
[[nodiscard]] std::string selfExecutable(const char* fallback);
