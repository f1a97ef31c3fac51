cmake_policy(VERSION 3.16)
# Runs `cargo rustc --print native-static-libs` for the staticlib and checks
# every library it names is on posewarp::posewarp's link line.
# Clean the crate itself (not its dependencies) so rustc runs and prints.
execute_process(COMMAND ${CMAKE_COMMAND} -E env CARGO_TARGET_DIR=${TARGET_DIR}
                ${CARGO} clean -p posewarp --manifest-path ${MANIFEST} RESULT_VARIABLE _ignored)
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env CARGO_TARGET_DIR=${TARGET_DIR}
          ${CARGO} rustc --lib --crate-type staticlib --manifest-path ${MANIFEST} -- --print native-static-libs
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cargo rustc failed:\n${err}")
endif()
string(REGEX MATCH "native-static-libs: ([^\n]*)" _ "${out}${err}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "rustc printed no native-static-libs line (is the build cached? remove ${TARGET_DIR}):\n${err}")
endif()
set(line "${CMAKE_MATCH_1}")
separate_arguments(libs UNIX_COMMAND "${line}")
set(expected ${EXPECTED})
list(TRANSFORM expected REPLACE "Threads::Threads" "pthread")
list(APPEND expected c)
foreach(flag IN LISTS libs)
  string(REGEX REPLACE "^-l" "" lib "${flag}")
  if(NOT lib IN_LIST expected)
    message(FATAL_ERROR "rustc says the staticlib needs ${flag}, which POSEWARP_NATIVE_LIBS (${EXPECTED}) lacks")
  endif()
endforeach()
message(STATUS "native-static-libs: ${line} -- all on the link line")
