# Stability map test: observed failure of each method within a factor 2 of the
# stability advisor's limit; the experiments are the tutorial's
# (tutorials/stabilityMap/experiments.hpp).
thermalDEM_add_test(test_stability_map test_stabilityMap.cpp)
target_include_directories(test_stability_map PRIVATE ${PROJECT_SOURCE_DIR}/tutorials/stabilityMap)
# The contact limit's restitution promise (|e_real - e| <= 1e-3 up to the limit)
thermalDEM_add_test(test_restitution_limit test_restitutionLimit.cpp)
target_include_directories(test_restitution_limit PRIVATE ${PROJECT_SOURCE_DIR}/tutorials/stabilityMap)
