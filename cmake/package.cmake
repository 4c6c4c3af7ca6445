# cmake --install puts the core library, its public headers, a CMake package
# (find_package(clothsim) -> clothsim::core) and a pkg-config file under the prefix.
include(CMakePackageConfigHelpers)
set(CLOTHSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/clothsim)

install(TARGETS clothsim_core EXPORT clothsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY core/include/clothsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT clothsimTargets NAMESPACE clothsim:: DESTINATION ${CLOTHSIM_CMAKE_DIR})

configure_package_config_file(cmake/clothsimConfig.cmake.in ${CMAKE_BINARY_DIR}/clothsimConfig.cmake
  INSTALL_DESTINATION ${CLOTHSIM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/clothsimConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/clothsimConfig.cmake ${CMAKE_BINARY_DIR}/clothsimConfigVersion.cmake
  DESTINATION ${CLOTHSIM_CMAKE_DIR})

# relative to the .pc file, so the package works wherever --prefix put it
file(RELATIVE_PATH CLOTHSIM_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(cmake/clothsim.pc.in ${CMAKE_BINARY_DIR}/clothsim.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/clothsim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
