# Cross build for aarch64 companion computers (Raspberry Pi 4/5, Jetson): Debian's
# crossbuild-essential-arm64 compilers against the arm64 Debian 12 sysroot made by
# toolchain/make_sysroot.sh, with cross-built tests run by qemu-aarch64-static on that
# sysroot (CMAKE_CROSSCOMPILING_EMULATOR: ctest and gtest_discover_tests use it).
#   toolchain/make_sysroot.sh && cmake --preset aarch64 && cmake --build --preset aarch64
# The sysroot is SNBV_SYSROOT (cache or environment), default ~/.cache/snbv/sysroot-arm64-bookworm.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

if(NOT SNBV_SYSROOT)
  if(DEFINED ENV{SNBV_SYSROOT})
    set(SNBV_SYSROOT $ENV{SNBV_SYSROOT})
  else()
    set(SNBV_SYSROOT $ENV{HOME}/.cache/snbv/sysroot-arm64-bookworm)
  endif()
endif()
if(NOT EXISTS ${SNBV_SYSROOT}/.snbv-sysroot)
  message(FATAL_ERROR "aarch64: no sysroot at ${SNBV_SYSROOT}; make it with toolchain/make_sysroot.sh")
endif()
set(SNBV_SYSROOT ${SNBV_SYSROOT} CACHE PATH "arm64 Debian 12 sysroot (toolchain/make_sysroot.sh)")
# try_compile projects re-read this file: hand them the sysroot.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES SNBV_SYSROOT)

set(CMAKE_SYSROOT ${SNBV_SYSROOT})
set(CMAKE_FIND_ROOT_PATH ${SNBV_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)  # host tools: idlc, clang, python
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
# libsystemd through pkg-config: the sysroot's .pc files, paths prefixed with the sysroot.
set(ENV{PKG_CONFIG_DIR} "")
set(ENV{PKG_CONFIG_LIBDIR} "${SNBV_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:${SNBV_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} ${SNBV_SYSROOT})
# The sysroot is not merged-/usr: let the linker find libraries' own dependencies there.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "-Wl,-rpath-link,${SNBV_SYSROOT}/lib/aarch64-linux-gnu -Wl,-rpath-link,${SNBV_SYSROOT}/usr/lib/aarch64-linux-gnu")
set(CMAKE_SHARED_LINKER_FLAGS_INIT ${CMAKE_EXE_LINKER_FLAGS_INIT})

find_program(SNBV_QEMU_AARCH64 qemu-aarch64-static)
if(SNBV_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${SNBV_QEMU_AARCH64} -L ${SNBV_SYSROOT})
endif()
