# What the companion computer gets: install() rules and the Debian package
# snbv-onboard_<version>_<arch>.deb (`cmake --build --preset onboard --target package`;
# `--preset aarch64` makes the arm64 one from the cross build).
#
#   <prefix>/bin                     snbv_onboard, snbv_candump
#   /etc/snbv                        onboard.yaml, planner.yaml (conffiles)
#   /etc/default/snbv-onboard        the unit's environment: ROS_DOMAIN_ID, CYCLONEDDS_URI (conffile)
#   <prefix>/lib/systemd/system      snbv-onboard.service
#   <prefix>/lib/systemd/network     80-snbv-can0.network (can0 at 1 Mbit/s; /etc/systemd/network overrides it)
#   <prefix>/share/doc/snbv-onboard  README.md, systemd.md, service.md, firmware_bridge.md
#
# The package's prefix is /usr (the unit runs /usr/bin/snbv_onboard). Depends comes from
# dpkg-shlibdeps on the installed binaries, i.e. from the shared libraries actually linked.
include(GNUInstallDirs)

set(SNBV_CONFIG_DIR /etc/snbv)  # fixed: the unit names these files
install(TARGETS snbv_onboard snbv_candump RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/config/onboard.yaml DESTINATION ${SNBV_CONFIG_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/config/planner/snbv.yaml DESTINATION ${SNBV_CONFIG_DIR} RENAME planner.yaml)
install(FILES ${PROJECT_SOURCE_DIR}/systemd/snbv-onboard.default DESTINATION /etc/default RENAME snbv-onboard)
install(FILES ${PROJECT_SOURCE_DIR}/systemd/snbv-onboard.service DESTINATION lib/systemd/system)
install(FILES ${PROJECT_SOURCE_DIR}/systemd/80-snbv-can0.network DESTINATION lib/systemd/network)
set(snbv_doc_dir ${CMAKE_INSTALL_DATAROOTDIR}/doc/snbv-onboard)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${snbv_doc_dir})
install(FILES ${PROJECT_SOURCE_DIR}/systemd/README.md DESTINATION ${snbv_doc_dir} RENAME systemd.md)
install(FILES ${PROJECT_SOURCE_DIR}/onboard/service/README.md DESTINATION ${snbv_doc_dir} RENAME service.md)
install(FILES ${PROJECT_SOURCE_DIR}/firmware_bridge/README.md DESTINATION ${snbv_doc_dir} RENAME firmware_bridge.md)

# Files under /etc are the administrator's: dpkg keeps their edits on upgrade.
set(snbv_conffiles ${CMAKE_BINARY_DIR}/debian/conffiles)
file(WRITE ${snbv_conffiles} "${SNBV_CONFIG_DIR}/onboard.yaml\n${SNBV_CONFIG_DIR}/planner.yaml\n/etc/default/snbv-onboard\n")

set(SNBV_PACKAGE_MAINTAINER "snbv maintainers <maintainers@example.invalid>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME snbv-onboard)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "snbv onboard service: semantic next-best-view search and acquisition")
# One string (string(CONCAT)): separate arguments to set() would make a list, whose ";"
# separators end up in the control file's Description.
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "Runs on a multirotor's companion computer as the systemd service snbv-onboard: depth and\n"
    "instance masks in (DDS), maps and the S-NBV planner, setpoints to the autopilot over CAN.\n"
    "Also snbv_candump, which decodes candump logs of the autopilot link.")
set(CPACK_PACKAGE_CONTACT ${SNBV_PACKAGE_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)
set(CPACK_STRIP_FILES ON)  # the vehicle needs no debug info; the build tree keeps it
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # snbv-onboard_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The package's architecture in Debian's terms: the host's, or in a cross build the one
# Debian names the target's GNU triplet by (aarch64-linux-gnu: arm64).
if(CMAKE_CROSSCOMPILING)
  execute_process(COMMAND dpkg-architecture -t ${CMAKE_LIBRARY_ARCHITECTURE} -qDEB_HOST_ARCH
                  OUTPUT_VARIABLE SNBV_DEB_ARCH ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
else()
  execute_process(COMMAND dpkg --print-architecture
                  OUTPUT_VARIABLE SNBV_DEB_ARCH ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
if(NOT SNBV_DEB_ARCH)
  message(FATAL_ERROR "no Debian architecture for ${CMAKE_LIBRARY_ARCHITECTURE} (dpkg-architecture: Debian package dpkg-dev)")
endif()
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${SNBV_DEB_ARCH})
# Cross build: Depends from the sysroot's packages. dpkg-shlibdeps maps each linked library
# to the package that ships it (dpkg-query --search) and reads that package's symbols or
# shlibs file for the versioned dependency, all through the dpkg database. Run as is it would
# consult the build host's database and find no arm64 library there (CPack passes
# --ignore-missing-info, so the Depends would silently lack them). So:
#  - the sysroot keeps a dpkg database of its packages (toolchain/sysroot_dpkg_db.sh, made
#    with the sysroot from the very .deb files it was unpacked from: exact versions and the
#    packages' own symbols/shlibs files, unlike a hand-kept shlibs.local);
#  - -l<sysroot>/{lib,usr/lib}/<triplet> make dpkg-shlibdeps find the libraries there;
#  - DPKG_ADMINDIR (inherited by the dpkg-query it runs) points at a copy of that database
#    whose file lists carry the sysroot's path (toolchain/sysroot_host_admindir.sh), since
#    dpkg-query matches the host path dpkg-shlibdeps found verbatim; made at packaging time,
#    so it always describes the sysroot as it is;
#  - DEB_HOST_ARCH makes dpkg-shlibdeps read the arm64 entries of the symbols files and use
#    aarch64-linux-gnu-objdump.
# tests/packaging/check_package.sh checks the result against the libraries the sysroot's
# loader actually resolves.
if(CMAKE_CROSSCOMPILING)
  if(NOT SNBV_SYSROOT)
    message(FATAL_ERROR "cross build without SNBV_SYSROOT: the package's Depends come from the sysroot (toolchain/aarch64-linux-gnu.cmake)")
  endif()
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
      ${SNBV_SYSROOT}/lib/${CMAKE_LIBRARY_ARCHITECTURE} ${SNBV_SYSROOT}/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
  set(snbv_cpack_cross ${CMAKE_BINARY_DIR}/SnbvCPackCross.cmake)
  set(snbv_admindir ${CMAKE_BINARY_DIR}/cpack-dpkg-admindir)
  file(WRITE ${snbv_cpack_cross}
    "# Written by toolchain/cmake/SnbvPackage.cmake; cpack includes it (CPACK_PROJECT_CONFIG_FILE).\n"
    "execute_process(COMMAND ${PROJECT_SOURCE_DIR}/toolchain/sysroot_host_admindir.sh ${SNBV_SYSROOT} ${snbv_admindir}\n"
    "                RESULT_VARIABLE snbv_rc)\n"
    "if(NOT snbv_rc EQUAL 0)\n"
    "  message(FATAL_ERROR \"no dpkg database of the sysroot ${SNBV_SYSROOT} for dpkg-shlibdeps\")\n"
    "endif()\n"
    "set(ENV{DPKG_ADMINDIR} ${snbv_admindir})\n"
    "set(ENV{DEB_HOST_ARCH} ${SNBV_DEB_ARCH})\n")
  set(CPACK_PROJECT_CONFIG_FILE ${snbv_cpack_cross})
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS systemd)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${snbv_conffiles} ${PROJECT_SOURCE_DIR}/toolchain/debian/postinst
    ${PROJECT_SOURCE_DIR}/toolchain/debian/prerm ${PROJECT_SOURCE_DIR}/toolchain/debian/postrm)
include(CPack)
