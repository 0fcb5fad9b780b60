# Stability map test (issue 6): observed failure of each method within a factor 2 of the
# stability advisor's limit; the experiments are shared with tutorials/stabilityMap.
thermalDEM_add_test(test_stability_map test_stabilityMap.cpp)
target_include_directories(test_stability_map PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
