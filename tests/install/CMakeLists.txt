# Install the library into a temporary prefix and build a consumer with find_package(thermalDEM).
add_test(NAME install.findPackage
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installAndConsume.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(install.findPackage PROPERTIES TIMEOUT 300 LABELS install)
