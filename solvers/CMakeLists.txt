foam_application(thermalDEMFoam ${CMAKE_CURRENT_SOURCE_DIR}/thermalDEMFoam)
