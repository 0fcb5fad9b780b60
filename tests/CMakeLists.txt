# Unit and verification tests (GoogleTest), one folder per library folder, and case-level tests.
find_package(GTest REQUIRED)
include(GoogleTest)

# thermalDEM_add_test(name source...): one GoogleTest executable, its tests registered by name.
function(thermalDEM_add_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE thermalDEM GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(exchange)
add_subdirectory(cases)
add_subdirectory(stability)
add_subdirectory(install)
add_subdirectory(docs)
