cmake_policy(VERSION 3.16)
# Builds the staticlib with --no-default-features (the no-io profile: the dev
# profile in a directory of its own, so it builds beside cargo test's), compiles tests/c/no_io.c
# against include/posewarp.h with POSEWARP_NO_IO, links and runs it; then
# checks that calling a file-format function does not compile there.
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env CARGO_TARGET_DIR=${TARGET_DIR}
          ${CARGO} build -p posewarp-ffi --lib --no-default-features --profile no-io --manifest-path ${MANIFEST}
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cargo build --no-default-features failed:\n${err}")
endif()
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -E copy ${TARGET_DIR}/no-io/libposewarp_ffi.a ${WORK_DIR}/libposewarp.a)
set(libs)
foreach(l IN LISTS LIBS)
  if(l STREQUAL "Threads::Threads")
    list(APPEND libs -lpthread)
  else()
    list(APPEND libs -l${l})
  endif()
endforeach()
set(flags -std=c11 -Wall -Wextra -Wpedantic -Werror -DPOSEWARP_NO_IO -I${INCLUDE_DIR} -I${INCLUDE_DIR}/../tests/c)
execute_process(
  COMMAND ${C_COMPILER} ${flags} ${SOURCE} -o ${WORK_DIR}/no_io ${WORK_DIR}/libposewarp.a
          -Wl,--gc-sections ${libs}
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "no_io.c does not build against the no-io library:\n${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/no_io RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "no_io failed:\n${out}${err}")
endif()
execute_process(
  COMMAND ${C_COMPILER} ${flags} -DEXPECT_NO_BVH -c ${SOURCE} -o ${WORK_DIR}/no_io_bvh.o
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "pw_bvh_load_file is still declared with POSEWARP_NO_IO")
endif()
message(STATUS "pw_bvh_load_file is hidden with POSEWARP_NO_IO, as it should be")
