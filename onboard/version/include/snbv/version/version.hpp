#pragma once
/// What every snbv binary prints for --version: the project version (CMake's
/// project(VERSION)) and the git revision of the sources it was built from. The revision
/// is read at build time (not configure time), so it follows commits without re-running
/// CMake; only this module's generated source recompiles when it changes.

namespace snbv {

/// Project version, e.g. "0.1.0". Static storage.
[[nodiscard]] const char* projectVersion() noexcept;

/// Git revision at build time: 12 hex digits, with "-dirty" when tracked files differed
/// from that commit; SNBV_GIT_REVISION when set at configure time (source tarballs);
/// "unknown" outside a git checkout. Static storage.
[[nodiscard]] const char* gitRevision() noexcept;

/// Prints "<program> <version> (git <revision>)\n" on stdout.
void printVersion(const char* program) noexcept;

}  // namespace snbv
