# Installs the build into a scratch prefix and builds tests/consumer against it,
# once through find_package and once through pkg-config.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f include/posewarp.h include/posewarp.hpp include/posewarp/instinct.hpp lib/libposewarp.a lib/cmake/posewarp/posewarpConfig.cmake
          lib/cmake/posewarp/posewarpConfigVersion.cmake lib/pkgconfig/posewarp.pc)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()

run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix}"
    "-DPOSEWARP_EXAMPLE1=${SOURCE_DIR}/../../examples/instinct_example1.cpp")
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
# the command-line tool, installed beside the library
execute_process(COMMAND "${prefix}/bin/posewarp" info builtin:walk RESULT_VARIABLE rc OUTPUT_VARIABLE said)
if(NOT rc EQUAL 0 OR NOT said MATCHES "21 bones")
  message(FATAL_ERROR "the installed posewarp tool failed (${rc}): ${said}")
endif()
execute_process(COMMAND "${WORK_DIR}/build/instinct_example1" --frames 3 RESULT_VARIABLE rc OUTPUT_VARIABLE rows)
string(REGEX MATCHALL "\n" lines "${rows}")
list(LENGTH lines n)
if(NOT rc EQUAL 0 OR NOT n EQUAL 441)  # 7 modes x 3 frames x 21 bones
  message(FATAL_ERROR "the installed kit's Example1 failed (${rc}) or printed ${n} rows, not 441")
endif()

find_program(PKG_CONFIG pkg-config)
if(NOT PKG_CONFIG)
  message(FATAL_ERROR "pkg-config is not installed: the pkg-config half of this test cannot run")
endif()
set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
run(${PKG_CONFIG} --cflags --libs posewarp)
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs posewarp OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE)
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${C_COMPILER} -std=c11 "${SOURCE_DIR}/main.c" -o "${WORK_DIR}/consumer_pc" ${flags})
run("${WORK_DIR}/consumer_pc")
