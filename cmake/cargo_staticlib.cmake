cmake_policy(VERSION 3.16)
# Builds the FFI crate's staticlib with cargo, copies it to the name the C side
# links (libposewarp.a) and records rustc's native-static-libs line in
# NATIVE_LIBS_FILE (the ctest native_libs reads it: no second build).
# cargo replays the note when the crate is fresh, so the file is always written.
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env CARGO_TARGET_DIR=${TARGET_DIR}
          ${CARGO} rustc -p posewarp-ffi --lib ${FEATURES} --profile ${PROFILE} --manifest-path ${MANIFEST}
          -- --print native-static-libs
  RESULT_VARIABLE rc ERROR_VARIABLE err)
# cargo's progress goes to stderr: show it whatever happened
message("${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cargo rustc -p posewarp-ffi failed (${rc})")
endif()
string(REGEX MATCH "native-static-libs: ([^\n]*)" _ "${err}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "rustc printed no native-static-libs line for the staticlib")
endif()
file(WRITE "${NATIVE_LIBS_FILE}" "${CMAKE_MATCH_1}\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${BUILT}" "${LIB}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "could not copy ${BUILT} to ${LIB}")
endif()
