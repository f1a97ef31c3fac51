# ctest: C and C++ tests against the header, the installed-package consumer,
# the native link line, and the cargo suite.
set(POSEWARP_WARNINGS -Wall -Wextra -Wpedantic -Werror)
# -DPOSEWARP_SANITIZE=ON builds the C and C++ tests with AddressSanitizer and UBSan.
option(POSEWARP_SANITIZE "Build the C and C++ tests with -fsanitize=address,undefined" OFF)
if(POSEWARP_SANITIZE)
  list(APPEND POSEWARP_WARNINGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# One C or C++ test program: posewarp_test(NAME SOURCES src... [OPTIONS flag...]
# [ARGS arg...]) builds it with the warnings above (C11 or C++17 by the first
# source's extension), links posewarp::posewarp and registers it with ctest,
# labelled `api`. The test script builds and runs them all again under the
# sanitizers: `posewarp_api_tests` builds them side by side (make builds the
# targets named on one command line one after another) and `ctest -L api` runs them.
add_custom_target(posewarp_api_tests)
function(posewarp_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "" "SOURCES;OPTIONS;ARGS")
  add_executable(${name} ${T_SOURCES})
  list(GET T_SOURCES 0 first)
  if(first MATCHES "\\.c$")
    set_target_properties(${name} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  else()
    set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  endif()
  target_compile_options(${name} PRIVATE ${POSEWARP_WARNINGS} ${T_OPTIONS})
  target_link_libraries(${name} PRIVATE posewarp::posewarp)
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS api)
  add_dependencies(posewarp_api_tests ${name})
endfunction()

# Each header compiles on its own, as C11 and as C++17.
posewarp_test(header_alone_c SOURCES c/header_alone.c)
posewarp_test(c_api SOURCES c/test_c_api.c)

# Loading, saving and bone mapping on Debian's assimp-testmodels.
set(POSEWARP_MODELS_DIR "/usr/share/assimp/models" CACHE PATH "assimp-testmodels' folder")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/c_io_scratch)
posewarp_test(c_io SOURCES c/test_c_io.c ARGS ${POSEWARP_MODELS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/c_io_scratch)

posewarp_test(cpp_api SOURCES cpp/test_cpp_api.cpp)

# The C++ header: compiles alone, links from two translation units, with GLM,
# and again without exceptions; every wrapper on good and bad input.
find_path(GLM_INCLUDE_DIR glm/gtc/quaternion.hpp)
if(NOT GLM_INCLUDE_DIR)
  message(FATAL_ERROR "GLM not found: install Debian's libglm-dev (scripts/test.sh does)")
endif()
set(POSEWARP_HPP_TESTS cpp/test_hpp_a.cpp cpp/test_hpp_b.cpp cpp/test_hpp_wrappers.cpp cpp/hpp_alone.cpp)
# The test script turns the builds without exceptions off in its release
# tree: its sanitizer tree builds and runs them (the same sources and checks).
option(POSEWARP_TEST_NOEXCEPT "Build the C++ header and port kit tests again with -fno-exceptions" ON)
posewarp_test(cpp_hpp SOURCES ${POSEWARP_HPP_TESTS})
set(POSEWARP_HPP_TARGETS cpp_hpp)
if(POSEWARP_TEST_NOEXCEPT)
  posewarp_test(cpp_hpp_noexcept SOURCES ${POSEWARP_HPP_TESTS} OPTIONS -fno-exceptions)
  list(APPEND POSEWARP_HPP_TARGETS cpp_hpp_noexcept)
endif()
target_include_directories(cpp_hpp SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
target_compile_definitions(cpp_hpp PRIVATE POSEWARP_WITH_GLM=1)
# (a folder each: the two write the same file names, and run side by side)
foreach(t ${POSEWARP_HPP_TARGETS})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${t}_scratch)
  set_tests_properties(${t} PROPERTIES ENVIRONMENT "POSEWARP_TEST_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/${t}_scratch")
endforeach()

# The port kit (include/posewarp/instinct.hpp): every ieResult path and member,
# with and without exceptions, the header alone in a unit of its own.
posewarp_test(port_kit SOURCES port/test_instinct.cpp port/instinct_alone.cpp)
if(POSEWARP_TEST_NOEXCEPT)
  posewarp_test(port_kit_noexcept SOURCES port/test_instinct.cpp port/instinct_alone.cpp OPTIONS -fno-exceptions)
endif()

# The ported Example1 against the transcription's (legacy) and the C ABI (default).
set(POSEWARP_LEGACY_CPP ${CMAKE_CURRENT_SOURCE_DIR}/legacy/cpp)
add_executable(example1_original port/example1_original.cpp ${POSEWARP_LEGACY_CPP}/ie/ie.cpp
  ${POSEWARP_LEGACY_CPP}/CMorphData.cpp ${POSEWARP_LEGACY_CPP}/CWarping.cpp ${POSEWARP_LEGACY_CPP}/bSpline.cpp
  ${POSEWARP_LEGACY_CPP}/graph.cpp)
set_target_properties(example1_original PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(example1_original PRIVATE ${POSEWARP_LEGACY_CPP} ${POSEWARP_LEGACY_CPP}/ie)
target_compile_options(example1_original PRIVATE -w)  # the original's code, warnings and all
target_link_libraries(example1_original PRIVATE posewarp::posewarp)
add_executable(example1_capi port/example1_capi.c)
set_target_properties(example1_capi PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_compile_options(example1_capi PRIVATE ${POSEWARP_WARNINGS})
target_link_libraries(example1_capi PRIVATE posewarp::posewarp)
add_executable(example1_compare port/compare.cpp)
set_target_properties(example1_compare PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(example1_compare PRIVATE ${POSEWARP_WARNINGS})
add_test(NAME port_example1
  COMMAND ${CMAKE_COMMAND} -DEX1=$<TARGET_FILE:instinct_example1> -DORIG=$<TARGET_FILE:example1_original>
          -DCAPI=$<TARGET_FILE:example1_capi> -DCMP=$<TARGET_FILE:example1_compare>
          -DMODELS=${POSEWARP_MODELS_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/port
          -P ${CMAKE_CURRENT_SOURCE_DIR}/port/run.cmake)

# The layer inside an engine's own graph: its frames where the engine's
# pose is the walk alone equal pw_layer_evaluate + the feet pass.
if(TARGET engine_graph)
  add_test(NAME engine_graph COMMAND engine_graph --frames 200 --check)
else()
  add_test(NAME engine_graph COMMAND ${CMAKE_COMMAND} -E echo
           "engine_graph: GLM is missing (install Debian's libglm-dev; scripts/test.sh does)")
  set_tests_properties(engine_graph PROPERTIES WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "^$")
endif()

# A crowd as an engine runs one: every character of every frame of both
# batches (split between two threads) equals its single calls bit for bit.
add_test(NAME crowd COMMAND crowd --characters 300 --frames 90 --threads 2 --check)

# A second program in the listing's style (tests/port/program2.cpp), one
# source compiled against the transcription and against the kit, compared
# row by row, arrays and calls (tests/port/program2.cmake).
add_executable(program2_original port/program2.cpp ${POSEWARP_LEGACY_CPP}/ie/ie.cpp
  ${POSEWARP_LEGACY_CPP}/CMorphData.cpp ${POSEWARP_LEGACY_CPP}/CWarping.cpp ${POSEWARP_LEGACY_CPP}/bSpline.cpp
  ${POSEWARP_LEGACY_CPP}/graph.cpp)
set_target_properties(program2_original PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(program2_original PRIVATE ${POSEWARP_LEGACY_CPP} ${POSEWARP_LEGACY_CPP}/ie)
target_compile_options(program2_original PRIVATE -w)
target_link_libraries(program2_original PRIVATE posewarp::posewarp)
add_executable(program2_kit port/program2.cpp)
set_target_properties(program2_kit PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_definitions(program2_kit PRIVATE POSEWARP_KIT)
target_compile_options(program2_kit PRIVATE ${POSEWARP_WARNINGS} -Werror)
target_link_libraries(program2_kit PRIVATE posewarp::posewarp)
add_executable(program2_compare port/compare2.cpp)
set_target_properties(program2_compare PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(program2_compare PRIVATE ${POSEWARP_WARNINGS})
add_test(NAME port_program2
  COMMAND ${CMAKE_COMMAND} -DKIT=$<TARGET_FILE:program2_kit> -DORIG=$<TARGET_FILE:program2_original>
          -DCMP=$<TARGET_FILE:program2_compare> -DMODELS=${POSEWARP_MODELS_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/program2 -P ${CMAKE_CURRENT_SOURCE_DIR}/port/program2.cmake)

# A build without the io feature: the library links and its header compiles
# a C program that sees no file-format functions (tests/no_io.cmake).
add_test(NAME no_io_build
  COMMAND ${CMAKE_COMMAND}
    -DCARGO=${CARGO}
    -DMANIFEST=${PROJECT_SOURCE_DIR}/Cargo.toml
    -DTARGET_DIR=${POSEWARP_CARGO_TARGET_DIR}
    -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/c/no_io.c
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/no_io
    "-DLIBS=${POSEWARP_NATIVE_LIBS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/no_io.cmake)
# (in the no-io profile's directory: it builds beside cargo_build)
set_tests_properties(no_io_build PROPERTIES TIMEOUT 900)

# The demo, headless, every view (see tests/demo.cmake).
if(POSEWARP_BUILD_DEMO)
  add_test(NAME demo_headless
    COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:posewarp_demo> -DCHECK=$<TARGET_FILE:posewarp_demo_check>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/demo -P ${CMAKE_CURRENT_SOURCE_DIR}/demo.cmake)
  set_tests_properties(demo_headless PROPERTIES TIMEOUT 600 COST 900)
endif()

# Install into a scratch prefix, then build an outside project with
# find_package(posewarp CONFIG REQUIRED) and with pkg-config, and run both.
add_test(NAME installed_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)

# The shared library's exported symbols and its ABI against abi/ (see
# tests/abi/check.cmake). (The header lists the io functions only with io.)
if(POSEWARP_BUILD_SHARED AND POSEWARP_IO)
  find_program(POSEWARP_NM nm)
  find_program(POSEWARP_ABIDW abidw)
  find_program(POSEWARP_ABIDIFF abidiff)
  find_program(POSEWARP_GZIP gzip)
  foreach(mode symbols gate)
    add_test(NAME abi_${mode}
      COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DLIB=$<TARGET_FILE:posewarp_shared>
              -DHEADER=${PROJECT_SOURCE_DIR}/include/posewarp.h -DABI_DIR=${PROJECT_SOURCE_DIR}/abi
              -DSERIES=${POSEWARP_SOVERSION} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/abi
              -DNM=${POSEWARP_NM} -DABIDW=${POSEWARP_ABIDW} -DABIDIFF=${POSEWARP_ABIDIFF} -DGZIP=${POSEWARP_GZIP}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/abi/check.cmake)
  endforeach()
endif()

# The imported target's system libraries are what rustc says the staticlib needs.
add_test(NAME native_libs
  COMMAND ${CMAKE_COMMAND}
    -DNATIVE_LIBS_FILE=${POSEWARP_NATIVE_LIBS_FILE}
    "-DEXPECTED=${POSEWARP_NATIVE_LIBS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/native_libs.cmake)

# The whole cargo suite: unit, integration, header and doc tests. One ctest
# builds every test target (cargo releases its lock once the build is done);
# the targets then run as ctests of their own, side by side with the rest:
# run one after another by a single `cargo test` they left a core idle for
# about a third of the run. Every command keeps --workspace, so features
# unify as in every other cargo step and nothing is built again.
set(POSEWARP_CARGO_TEST ${CMAKE_COMMAND} -E env CARGO_TARGET_DIR=${POSEWARP_CARGO_TARGET_DIR}
    ${CARGO} test --workspace --manifest-path ${PROJECT_SOURCE_DIR}/Cargo.toml)
add_test(NAME cargo_build COMMAND ${POSEWARP_CARGO_TEST} --no-run)
# The integration test targets; cargo_targets fails when a target is missing here.
set(POSEWARP_CARGO_TEST_TARGETS suite limits no_panic threads ffi_table header held robustness cli)
foreach(target IN LISTS POSEWARP_CARGO_TEST_TARGETS)
  add_test(NAME cargo_${target} COMMAND ${POSEWARP_CARGO_TEST} --test ${target})
endforeach()
# (--lib alone: --bins would build the tool's main.rs as a test, which its
# Cargo.toml keeps out with test = false; cargo_targets fails if a binary
# ever has unit tests to run)
add_test(NAME cargo_unit COMMAND ${POSEWARP_CARGO_TEST} --lib)
add_test(NAME cargo_doc COMMAND ${POSEWARP_CARGO_TEST} --doc)
add_test(NAME cargo_targets
  COMMAND ${CMAKE_COMMAND} -DCARGO=${CARGO} -DMANIFEST=${PROJECT_SOURCE_DIR}/Cargo.toml
          "-DREGISTERED=${POSEWARP_CARGO_TEST_TARGETS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cargo_targets.cmake)
list(TRANSFORM POSEWARP_CARGO_TEST_TARGETS PREPEND cargo_ OUTPUT_VARIABLE _cargo_runs)
set_tests_properties(${_cargo_runs} cargo_unit cargo_doc PROPERTIES FIXTURES_REQUIRED cargo TIMEOUT 900)
# The build first, beside the demo (ctest starts tests of higher COST first);
# the suite, the longest run, as soon as the build is done.
set_tests_properties(cargo_build PROPERTIES FIXTURES_SETUP cargo TIMEOUT 1200 COST 1000)
set_tests_properties(cargo_suite PROPERTIES COST 950)
set_tests_properties(installed_consumer native_libs PROPERTIES TIMEOUT 900)
