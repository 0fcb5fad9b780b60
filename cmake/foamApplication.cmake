# foam_application(<name> <dir>): build an OpenFOAM application from its Make/files and
# Make/options, as wmake would, against the OpenFOAM found by bin/foamBootstrap.
#
# Make/options is the source of truth, in OpenFOAM's own form (EXE_INC, EXE_LIBS);
# $(LIB_SRC) is OpenFOAM's src/ and $(THERMALDEM_INCLUDE) holds this project's headers as
# "thermalDEM/<folder>/<file>.hpp" (build/include, see thermalDEMInstall.cmake).
# The compile flags are wmake's linux64Gcc Opt rules for a double-precision, 32-bit-label
# build (WM_DP, WM_LABEL_SIZE=32), which is how Debian's libopenfoam is built.

set(FOAM_ENV_FILE "$ENV{HOME}/.cache/thermalDEMFoam/foam.env" CACHE FILEPATH
    "File written by bin/foamBootstrap naming FOAM_SRC and FOAM_LIBBIN")
if(DEFINED ENV{THERMALDEM_CACHE})
    set(FOAM_ENV_FILE "$ENV{THERMALDEM_CACHE}/foam.env")
endif()
if(NOT EXISTS "${FOAM_ENV_FILE}")
    message(FATAL_ERROR "${FOAM_ENV_FILE} not found: run bin/foamBootstrap (./Allwmake does) first")
endif()
file(STRINGS "${FOAM_ENV_FILE}" _foamEnv REGEX "^FOAM_")
foreach(_line IN LISTS _foamEnv)
    string(REGEX REPLACE "^([A-Z_]+)=(.*)$" "\\1;\\2" _kv "${_line}")
    list(GET _kv 0 _k)
    list(GET _kv 1 _v)
    set(${_k} "${_v}")
endforeach()
foreach(_k FOAM_SRC FOAM_LIBBIN)
    if(NOT ${_k})
        message(FATAL_ERROR "${FOAM_ENV_FILE} does not set ${_k}: run bin/foamBootstrap again")
    endif()
endforeach()
if(NOT EXISTS "${FOAM_SRC}/OpenFOAM/lnInclude/argList.H")
    message(FATAL_ERROR "${FOAM_SRC}/OpenFOAM/lnInclude is missing or incomplete: "
        "run bin/foamBootstrap, which rebuilds a broken cache")
endif()
message(STATUS "OpenFOAM sources: ${FOAM_SRC}, libraries: ${FOAM_LIBBIN}")

set(FOAM_CXX_FLAGS -m64 -pthread -DOPENFOAM=1912 -DWM_DP -DWM_LABEL_SIZE=32 -DNoRepository
    -ftemplate-depth-100 -Wno-deprecated-copy -Wno-unused-parameter -Wno-attributes
    -Wno-unknown-pragmas -Wno-invalid-offsetof -Wno-deprecated-declarations)

# Read "NAME = value \" continuation blocks of a wmake options file.
function(_foam_read_make_var file var out)
    file(READ "${file}" _text)
    string(REGEX REPLACE "\\\\\n" " " _text "${_text}")
    string(REGEX MATCH "(^|\n)[ \t]*${var}[ \t]*=[^\n]*" _line "${_text}")
    string(REGEX REPLACE "^\n?[ \t]*${var}[ \t]*=" "" _line "${_line}")
    string(REPLACE "$(LIB_SRC)" "${FOAM_SRC}" _line "${_line}")
    string(REPLACE "$(THERMALDEM_INCLUDE)" "${PROJECT_BINARY_DIR}/include" _line "${_line}")
    string(REPLACE "$(FOAM_LIBBIN)" "${FOAM_LIBBIN}" _line "${_line}")
    separate_arguments(_list UNIX_COMMAND "${_line}")
    set(${out} "${_list}" PARENT_SCOPE)
endfunction()

function(foam_application name dir)
    file(STRINGS "${dir}/Make/files" _files REGEX "^[^ \t#=]+\\.C[ \t]*$")
    list(TRANSFORM _files STRIP)
    list(TRANSFORM _files PREPEND "${dir}/")
    _foam_read_make_var("${dir}/Make/options" EXE_INC _inc)
    _foam_read_make_var("${dir}/Make/options" EXE_LIBS _libs)

    # relative include folders are relative to the application, as for wmake
    set(_incAbs "")
    foreach(_i IN LISTS _inc)
        if(_i MATCHES "^-I([^/].*)$")
            set(_i "-I${dir}/${CMAKE_MATCH_1}")
        endif()
        list(APPEND _incAbs "${_i}")
    endforeach()
    # -l<name> of a library this project builds links that target (and its dependencies)
    set(_libsResolved "")
    foreach(_l IN LISTS _libs)
        if(_l MATCHES "^-l(.+)$")
            if(TARGET ${CMAKE_MATCH_1})
                set(_l ${CMAKE_MATCH_1})
            endif()
        endif()
        list(APPEND _libsResolved "${_l}")
    endforeach()

    add_executable(${name} ${_files})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
    target_include_directories(${name} PRIVATE "${dir}" "${FOAM_SRC}/OpenFOAM/lnInclude"
        "${FOAM_SRC}/OSspecific/POSIX/lnInclude")
    target_compile_options(${name} PRIVATE ${FOAM_CXX_FLAGS} ${_incAbs})
    target_link_directories(${name} PRIVATE "${FOAM_LIBBIN}")
    # wmake links applications with --no-as-needed so libraries that only register
    # run-time-selectable models (fvOptions, turbulence models) are kept
    target_link_options(${name} PRIVATE "LINKER:--add-needed" "LINKER:--no-as-needed")
    target_link_libraries(${name} PRIVATE ${_libsResolved} -lOpenFOAM -ldl -lm)
endfunction()
