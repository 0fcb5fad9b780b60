# Include layout and install rules of libthermalDEM, the solver and the tools.
#
# Includes carry the project prefix, "thermalDEM/dem/system.hpp": build/include/thermalDEM is a
# link to libthermalDEM/, and the install tree has the headers under <prefix>/include/thermalDEM.
#
# Components: "library" (libthermalDEM, headers, CMake package) and "applications" (the solver
# and bin/ tools: to $FOAM_USER_APPBIN when it is set at configure time, else <prefix>/bin).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(THERMALDEM_BUILD_INCLUDE "${PROJECT_BINARY_DIR}/include")
file(MAKE_DIRECTORY "${THERMALDEM_BUILD_INCLUDE}")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/libthermalDEM" "${THERMALDEM_BUILD_INCLUDE}/thermalDEM"
     SYMBOLIC)
target_include_directories(thermalDEM PUBLIC
    $<BUILD_INTERFACE:${THERMALDEM_BUILD_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

set(THERMALDEM_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/thermalDEM")
install(TARGETS thermalDEM EXPORT thermalDEMTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/libthermalDEM/"
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/thermalDEM" COMPONENT library
    FILES_MATCHING PATTERN "*.hpp")
install(EXPORT thermalDEMTargets NAMESPACE thermalDEM::
    DESTINATION "${THERMALDEM_CMAKE_DIR}" COMPONENT library)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/thermalDEMConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/thermalDEMConfig.cmake" INSTALL_DESTINATION "${THERMALDEM_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/thermalDEMConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/thermalDEMConfig.cmake"
    "${PROJECT_BINARY_DIR}/thermalDEMConfigVersion.cmake"
    DESTINATION "${THERMALDEM_CMAKE_DIR}" COMPONENT library)

if(DEFINED ENV{FOAM_USER_APPBIN} AND NOT "$ENV{FOAM_USER_APPBIN}" STREQUAL "")
    set(THERMALDEM_APPBIN "$ENV{FOAM_USER_APPBIN}" CACHE PATH "Where the solver and tools go")
else()
    set(THERMALDEM_APPBIN "${CMAKE_INSTALL_BINDIR}" CACHE PATH "Where the solver and tools go")
endif()
if(TARGET thermalDEMFoam)
    install(TARGETS thermalDEMFoam RUNTIME DESTINATION "${THERMALDEM_APPBIN}"
        COMPONENT applications)
endif()
