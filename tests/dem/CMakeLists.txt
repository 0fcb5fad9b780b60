# DEM engine tests (issue: DEM engine)
thermalDEM_add_test(test_dem_chungOoi test_chungOoi.cpp)
thermalDEM_add_test(test_dem_laws test_laws.cpp)
thermalDEM_add_test(test_dem_conservation test_conservation.cpp)
