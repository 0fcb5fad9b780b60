# The documentation against the code: docs/thermalDEMProperties.md lists exactly the keywords
# the solver reads and the models the library selects by name (keywordReference.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_executable(listModels listModels.cpp)
target_link_libraries(listModels PRIVATE thermalDEM)
add_test(NAME docs.keywordReference
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/keywordReference.py
            ${PROJECT_SOURCE_DIR} $<TARGET_FILE:listModels>)
