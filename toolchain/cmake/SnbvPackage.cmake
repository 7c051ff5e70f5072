# What the companion computer gets: install() rules and the Debian package
# snbv-onboard_<version>_<arch>.deb (`cmake --build --preset onboard --target package`).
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
set(CPACK_PACKAGE_DESCRIPTION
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
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS systemd)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${snbv_conffiles} ${PROJECT_SOURCE_DIR}/toolchain/debian/postinst
    ${PROJECT_SOURCE_DIR}/toolchain/debian/prerm ${PROJECT_SOURCE_DIR}/toolchain/debian/postrm)
include(CPack)
