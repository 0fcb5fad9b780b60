# Exchange model tests (issue: Exchange models)
thermalDEM_add_test(test_exchange_drag test_drag.cpp)
thermalDEM_add_test(test_exchange_convection test_convection.cpp)
thermalDEM_add_test(test_exchange_revVoidFraction test_revVoidFraction.cpp)
