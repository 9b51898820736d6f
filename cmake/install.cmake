# SPDX-License-Identifier: GPL-3.0-or-later
include(CMakePackageConfigHelpers)
install(TARGETS corosub EXPORT corosubTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS corosub_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/corosub DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/corosub/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/corosub)
install(EXPORT corosubTargets NAMESPACE corosub:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/corosub)
configure_package_config_file(cmake/corosubConfig.cmake.in
  ${PROJECT_BINARY_DIR}/corosubConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/corosub)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/corosubConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/corosubConfig.cmake ${PROJECT_BINARY_DIR}/corosubConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/corosub)
# the .pc file finds the prefix relative to its own folder (relocatable installs)
file(RELATIVE_PATH CSUB_PC_PREFIX_REL "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
string(REGEX REPLACE "/$" "" CSUB_PC_PREFIX_REL "${CSUB_PC_PREFIX_REL}")
configure_file(cmake/corosub.pc.in ${PROJECT_BINARY_DIR}/corosub.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/corosub.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
