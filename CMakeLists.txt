# posewarp: builds the Rust staticlib with cargo and exposes posewarp::posewarp.
# No Corrosion and nothing fetched at configure time: the cargo step is a
# custom command, the library an IMPORTED target.
cmake_minimum_required(VERSION 3.16)
project(posewarp VERSION 0.2.0 LANGUAGES C CXX)

include(CTest)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_program(CARGO cargo HINTS "$ENV{HOME}/.cargo/bin" REQUIRED)
find_package(Threads REQUIRED)

# The Rust library's cargo profile: dev for Debug builds, release otherwise,
# unless set (a sanitizer build of the C and C++ tests links the release
# library: the Rust side is not instrumented either way).
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(POSEWARP_DEFAULT_CARGO_PROFILE dev)
else()
  set(POSEWARP_DEFAULT_CARGO_PROFILE release)
endif()
set(POSEWARP_CARGO_PROFILE "${POSEWARP_DEFAULT_CARGO_PROFILE}" CACHE STRING "cargo profile of the library (dev or release)")
if(POSEWARP_CARGO_PROFILE STREQUAL "dev")
  set(POSEWARP_CARGO_DIR debug)
else()
  set(POSEWARP_CARGO_DIR ${POSEWARP_CARGO_PROFILE})
endif()

# Without the `io` feature (BVH, glTF) the library drops the gltf crate, and
# the header hides the file-format functions behind POSEWARP_NO_IO.
option(POSEWARP_IO "Build with BVH and glTF support (cargo feature io)" ON)
if(POSEWARP_IO)
  set(POSEWARP_CARGO_FEATURES "")
  set(POSEWARP_DEFINES "")
else()
  set(POSEWARP_CARGO_FEATURES --no-default-features)
  set(POSEWARP_DEFINES POSEWARP_NO_IO)
endif()

set(POSEWARP_CARGO_TARGET_DIR "${CMAKE_BINARY_DIR}/cargo" CACHE PATH "cargo's target directory")
# The FFI crate (ffi/, posewarp-ffi) builds libposewarp_ffi.a; it is installed and
# linked as libposewarp.a, the library's name on the C side.
set(POSEWARP_LIB_BUILT "${POSEWARP_CARGO_TARGET_DIR}/${POSEWARP_CARGO_DIR}/${CMAKE_STATIC_LIBRARY_PREFIX}posewarp_ffi${CMAKE_STATIC_LIBRARY_SUFFIX}")
set(POSEWARP_LIB "${CMAKE_BINARY_DIR}/lib/${CMAKE_STATIC_LIBRARY_PREFIX}posewarp${CMAKE_STATIC_LIBRARY_SUFFIX}")
set(POSEWARP_NATIVE_LIBS_FILE "${CMAKE_BINARY_DIR}/native-static-libs.txt")
file(GLOB_RECURSE POSEWARP_RUST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.rs" "${CMAKE_CURRENT_SOURCE_DIR}/ffi/src/*.rs")

add_custom_command(
  OUTPUT "${POSEWARP_LIB}" "${POSEWARP_NATIVE_LIBS_FILE}"
  BYPRODUCTS "${POSEWARP_LIB_BUILT}"
  COMMAND ${CMAKE_COMMAND} -DCARGO=${CARGO} -DTARGET_DIR=${POSEWARP_CARGO_TARGET_DIR}
          "-DFEATURES=${POSEWARP_CARGO_FEATURES}" -DPROFILE=${POSEWARP_CARGO_PROFILE}
          -DMANIFEST=${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml -DBUILT=${POSEWARP_LIB_BUILT} -DLIB=${POSEWARP_LIB}
          -DNATIVE_LIBS_FILE=${POSEWARP_NATIVE_LIBS_FILE} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cargo_staticlib.cmake
  DEPENDS ${POSEWARP_RUST_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/ffi/Cargo.toml"
          "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.lock" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/cargo_staticlib.cmake"
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  COMMENT "cargo build posewarp-ffi (${POSEWARP_CARGO_PROFILE})"
  USES_TERMINAL)
add_custom_target(posewarp_cargo ALL DEPENDS "${POSEWARP_LIB}" "${POSEWARP_NATIVE_LIBS_FILE}")

# The command-line tool (cli/: `posewarp info|warp|jog|equalise|crowd|plot`),
# built by cargo like the library and installed beside it.
option(POSEWARP_BUILD_CLI "Build and install the posewarp command-line tool" ON)
# The tool's cargo profile, the library's by default. The test script builds
# it with `dev`, the profile `cargo test` builds it with for its own tests
# (with the same features), so it is compiled once.
set(POSEWARP_CLI_CARGO_PROFILE "${POSEWARP_CARGO_PROFILE}" CACHE STRING "cargo profile of the posewarp tool")
if(POSEWARP_BUILD_CLI)
  if(POSEWARP_CLI_CARGO_PROFILE STREQUAL "dev")
    set(POSEWARP_CLI_CARGO_DIR debug)
  else()
    set(POSEWARP_CLI_CARGO_DIR ${POSEWARP_CLI_CARGO_PROFILE})
  endif()
  set(POSEWARP_CLI "${POSEWARP_CARGO_TARGET_DIR}/${POSEWARP_CLI_CARGO_DIR}/posewarp${CMAKE_EXECUTABLE_SUFFIX}")
  file(GLOB_RECURSE POSEWARP_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/src/*.rs")
  # (a stamp as the output: a path ending in .../posewarp would name the library's target)
  set(POSEWARP_CLI_STAMP "${CMAKE_BINARY_DIR}/posewarp_cli.stamp")
  add_custom_command(
    OUTPUT "${POSEWARP_CLI_STAMP}"
    COMMAND ${CMAKE_COMMAND} -E env CARGO_TARGET_DIR=${POSEWARP_CARGO_TARGET_DIR}
            ${CARGO} build -p posewarp-cli --bin posewarp --profile ${POSEWARP_CLI_CARGO_PROFILE} --manifest-path ${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml
    COMMAND ${CMAKE_COMMAND} -E touch "${POSEWARP_CLI_STAMP}"
    DEPENDS ${POSEWARP_RUST_SOURCES} ${POSEWARP_CLI_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/cli/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.lock"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    COMMENT "cargo build posewarp-cli (${POSEWARP_CLI_CARGO_PROFILE})"
    USES_TERMINAL)
  add_custom_target(posewarp_cli ALL DEPENDS "${POSEWARP_CLI_STAMP}")
  add_dependencies(posewarp_cli posewarp_cargo)  # one cargo at a time in one target directory
  install(PROGRAMS "${POSEWARP_CLI}" DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# What `rustc --print native-static-libs` says the staticlib needs
# (-lgcc_s -lutil -lrt -lpthread -lm -ldl -lc); the ctest native_libs checks it.
set(POSEWARP_NATIVE_LIBS gcc_s util rt Threads::Threads m dl)

add_library(posewarp STATIC IMPORTED GLOBAL)
add_library(posewarp::posewarp ALIAS posewarp)
set_target_properties(posewarp PROPERTIES
  IMPORTED_LOCATION "${POSEWARP_LIB}"
  INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/include"
  INTERFACE_LINK_LIBRARIES "${POSEWARP_NATIVE_LIBS}"
  INTERFACE_COMPILE_DEFINITIONS "${POSEWARP_DEFINES}")
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set_property(TARGET posewarp APPEND PROPERTY INTERFACE_LINK_OPTIONS "LINKER:--gc-sections")
endif()
add_dependencies(posewarp posewarp_cargo)

# ---- the shared library: the same archive linked whole into libposewarp.so ----
# (the same header; SONAME libposewarp.so.MAJOR.MINOR, one series per minor
# version while 0.x; only the pw_* functions exported, each with the symbol
# version POSEWARP_MAJOR.MINOR: cmake/posewarp.map.in). abi/ holds the
# exported symbols and the ABI baseline the ctests abi_symbols and abi_gate
# check it against.
option(POSEWARP_BUILD_SHARED "Build and install libposewarp.so beside libposewarp.a" ON)
set(POSEWARP_SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
set(POSEWARP_SONAME "${CMAKE_SHARED_LIBRARY_PREFIX}posewarp${CMAKE_SHARED_LIBRARY_SUFFIX}.${POSEWARP_SOVERSION}")
if(POSEWARP_BUILD_SHARED)
  if(NOT CMAKE_SYSTEM_NAME STREQUAL "Linux")
    message(FATAL_ERROR "POSEWARP_BUILD_SHARED links the archive with GNU ld's --whole-archive and a version script: Linux only (set it OFF)")
  endif()
  configure_file(cmake/posewarp.map.in "${CMAKE_BINARY_DIR}/posewarp.map" @ONLY)
  file(WRITE "${CMAKE_BINARY_DIR}/posewarp_shared.c" "/* no code of its own: libposewarp.a linked whole */\n")
  add_library(posewarp_shared SHARED "${CMAKE_BINARY_DIR}/posewarp_shared.c")
  add_library(posewarp::shared ALIAS posewarp_shared)
  set_target_properties(posewarp_shared PROPERTIES
    OUTPUT_NAME posewarp
    VERSION ${PROJECT_VERSION}
    SOVERSION ${POSEWARP_SOVERSION}
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib"
    LINK_DEPENDS "${POSEWARP_LIB};${CMAKE_BINARY_DIR}/posewarp.map")
  target_link_options(posewarp_shared PRIVATE
    "LINKER:--whole-archive" "${POSEWARP_LIB}" "LINKER:--no-whole-archive"
    "LINKER:--version-script=${CMAKE_BINARY_DIR}/posewarp.map" "LINKER:--gc-sections" "LINKER:-z,defs")
  target_link_libraries(posewarp_shared PRIVATE gcc_s util rt Threads::Threads m dl)
  target_include_directories(posewarp_shared INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
  target_compile_definitions(posewarp_shared INTERFACE ${POSEWARP_DEFINES})
  add_dependencies(posewarp_shared posewarp_cargo)
  install(TARGETS posewarp_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()

# ---- install: library, header, CMake package, pkg-config ----
install(FILES "${POSEWARP_LIB}" DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/posewarp.h include/posewarp.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/posewarp/instinct.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/posewarp)
set(POSEWARP_SHARED_FILE "${CMAKE_SHARED_LIBRARY_PREFIX}posewarp${CMAKE_SHARED_LIBRARY_SUFFIX}.${PROJECT_VERSION}")
configure_package_config_file(cmake/posewarpConfig.cmake.in
  "${CMAKE_BINARY_DIR}/posewarpConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/posewarp
  PATH_VARS CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/posewarpConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/posewarpConfig.cmake" "${CMAKE_BINARY_DIR}/posewarpConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/posewarp)
if(POSEWARP_IO)
  set(POSEWARP_PC_CFLAGS "")
else()
  set(POSEWARP_PC_CFLAGS " -DPOSEWARP_NO_IO")
endif()
configure_file(cmake/posewarp.pc.in "${CMAKE_BINARY_DIR}/posewarp.pc" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/posewarp.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(POSEWARP_BUILD_SHARED)
  configure_file(cmake/posewarp-shared.pc.in "${CMAKE_BINARY_DIR}/posewarp-shared.pc" @ONLY)
  install(FILES "${CMAKE_BINARY_DIR}/posewarp-shared.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()

# ---- the stick-man demo (cpp_demo/) ----
option(POSEWARP_BUILD_DEMO "Build the GLFW + GLM stick-man demo" ON)
if(POSEWARP_BUILD_DEMO)
  add_subdirectory(cpp_demo)
endif()

# ---- example: the layer inside an engine's graph (examples/engine_graph.cpp, GLM) ----
# (without GLM the example is not built, and its ctest fails saying so)
find_path(POSEWARP_EXAMPLE_GLM_DIR glm/glm.hpp)
if(POSEWARP_EXAMPLE_GLM_DIR)
  add_executable(engine_graph examples/engine_graph.cpp)
  set_target_properties(engine_graph PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_include_directories(engine_graph PRIVATE ${POSEWARP_EXAMPLE_GLM_DIR})
  target_compile_options(engine_graph PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(engine_graph PRIVATE posewarp::posewarp)
else()
  message(WARNING "examples/engine_graph.cpp needs GLM (Debian's libglm-dev): not built; its ctest will fail")
endif()

# ---- example: a crowd as an engine runs one (examples/crowd.cpp): both batches, threads ----
add_executable(crowd examples/crowd.cpp)
set_target_properties(crowd PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(crowd PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(crowd PRIVATE posewarp::posewarp)

# ---- tests ----
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# ---- example: the warp in numbers, from C (examples/warp_example.c) ----
add_executable(warp_example examples/warp_example.c)
set_target_properties(warp_example PROPERTIES C_STANDARD 11)
target_compile_options(warp_example PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(warp_example PRIVATE posewarp::posewarp)

# ---- the thesis's Example1 ported with the port kit (include/posewarp/instinct.hpp) ----
add_executable(instinct_example1 examples/instinct_example1.cpp)
set_target_properties(instinct_example1 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(instinct_example1 PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(instinct_example1 PRIVATE posewarp::posewarp)
