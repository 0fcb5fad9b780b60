# The documentation against the code: docs/thermalDEMProperties.md lists exactly the keywords
# the solver reads and the models the library selects by name (keywordReference.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_executable(listModels listModels.cpp)
target_link_libraries(listModels PRIVATE thermalDEM)
add_test(NAME docs.keywordReference
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/keywordReference.py
            ${PROJECT_SOURCE_DIR} $<TARGET_FILE:listModels>)

# every command of docs/your-own-case.md, run in order (needs the solver; 2 ranks for its
# parallel run)
if(THERMALDEM_SOLVER)
    add_test(NAME docs.yourOwnCase
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/yourOwnCase.sh ${CMAKE_CURRENT_BINARY_DIR}/yourOwnCase)
    set_tests_properties(docs.yourOwnCase PROPERTIES PROCESSORS 2 TIMEOUT 1200
        ENVIRONMENT "THERMALDEM_BUILD=${PROJECT_BINARY_DIR}")
endif()
