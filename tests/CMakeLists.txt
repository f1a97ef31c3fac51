# ctest: C and C++ tests against the header, the installed-package consumer,
# the native link line, and the cargo suite.
set(POSEWARP_WARNINGS -Wall -Wextra -Wpedantic -Werror)
# -DPOSEWARP_SANITIZE=ON builds the C and C++ tests with AddressSanitizer and UBSan.
option(POSEWARP_SANITIZE "Build the C and C++ tests with -fsanitize=address,undefined" OFF)
if(POSEWARP_SANITIZE)
  list(APPEND POSEWARP_WARNINGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Each header compiles on its own, as C11 and as C++17.
add_executable(header_alone_c c/header_alone.c)
set_target_properties(header_alone_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(header_alone_c PRIVATE ${POSEWARP_WARNINGS})
target_link_libraries(header_alone_c PRIVATE posewarp::posewarp)
add_test(NAME header_alone_c COMMAND header_alone_c)

add_executable(c_api c/test_c_api.c)
set_target_properties(c_api PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_api PRIVATE ${POSEWARP_WARNINGS})
target_link_libraries(c_api PRIVATE posewarp::posewarp)
add_test(NAME c_api COMMAND c_api)

# Loading, saving and bone mapping on Debian's assimp-testmodels.
set(POSEWARP_MODELS_DIR "/usr/share/assimp/models" CACHE PATH "assimp-testmodels' folder")
add_executable(c_io c/test_c_io.c)
set_target_properties(c_io PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_io PRIVATE ${POSEWARP_WARNINGS})
target_link_libraries(c_io PRIVATE posewarp::posewarp)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/c_io_scratch)
add_test(NAME c_io COMMAND c_io ${POSEWARP_MODELS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/c_io_scratch)

add_executable(cpp_api cpp/test_cpp_api.cpp)
set_target_properties(cpp_api PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(cpp_api PRIVATE ${POSEWARP_WARNINGS})
target_link_libraries(cpp_api PRIVATE posewarp::posewarp)
add_test(NAME cpp_api COMMAND cpp_api)

# The C++ header: compiles alone, links from two translation units, with GLM.
find_path(GLM_INCLUDE_DIR glm/gtc/quaternion.hpp)
add_executable(cpp_hpp cpp/test_hpp_a.cpp cpp/test_hpp_b.cpp cpp/hpp_alone.cpp)
set_target_properties(cpp_hpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(cpp_hpp PRIVATE ${POSEWARP_WARNINGS})
target_link_libraries(cpp_hpp PRIVATE posewarp::posewarp)
if(GLM_INCLUDE_DIR)
  target_include_directories(cpp_hpp SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
  target_compile_definitions(cpp_hpp PRIVATE POSEWARP_WITH_GLM=1)
else()
  message(FATAL_ERROR "GLM not found: install Debian's libglm-dev (scripts/test.sh does)")
endif()
add_test(NAME cpp_hpp COMMAND cpp_hpp)

# The same header in a build without exceptions.
add_executable(cpp_hpp_noexcept cpp/test_hpp_a.cpp cpp/test_hpp_b.cpp cpp/hpp_alone.cpp)
set_target_properties(cpp_hpp_noexcept PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(cpp_hpp_noexcept PRIVATE ${POSEWARP_WARNINGS} -fno-exceptions)
target_link_libraries(cpp_hpp_noexcept PRIVATE posewarp::posewarp)
add_test(NAME cpp_hpp_noexcept COMMAND cpp_hpp_noexcept)

# The demo, headless, every view (see tests/demo.cmake).
if(POSEWARP_BUILD_DEMO)
  add_test(NAME demo_headless
    COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:posewarp_demo> -DCHECK=$<TARGET_FILE:posewarp_demo_check>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/demo -P ${CMAKE_CURRENT_SOURCE_DIR}/demo.cmake)
  set_tests_properties(demo_headless PROPERTIES TIMEOUT 600)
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

# The imported target's system libraries are what rustc says the staticlib needs.
add_test(NAME native_libs
  COMMAND ${CMAKE_COMMAND}
    -DCARGO=${CARGO}
    -DMANIFEST=${PROJECT_SOURCE_DIR}/Cargo.toml
    -DTARGET_DIR=${CMAKE_BINARY_DIR}/native-libs-check
    "-DEXPECTED=${POSEWARP_NATIVE_LIBS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/native_libs.cmake)

# The whole cargo suite: unit, integration, header and doc tests.
add_test(NAME cargo_test
  COMMAND ${CMAKE_COMMAND} -E env CARGO_TARGET_DIR=${POSEWARP_CARGO_TARGET_DIR}
          ${CARGO} test --workspace --manifest-path ${PROJECT_SOURCE_DIR}/Cargo.toml)
set_tests_properties(cargo_test PROPERTIES TIMEOUT 1200)
set_tests_properties(installed_consumer native_libs PROPERTIES TIMEOUT 900)
