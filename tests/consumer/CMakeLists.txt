# An outside project that finds the installed posewarp package.
cmake_minimum_required(VERSION 3.16)
project(posewarp_consumer LANGUAGES C CXX)
find_package(posewarp 0.2 CONFIG REQUIRED)
add_executable(consumer main.c)
set_target_properties(consumer PROPERTIES C_STANDARD 11)
target_link_libraries(consumer PRIVATE posewarp::posewarp)

# The same program against the shared library (its soname in the binary).
if(NOT TARGET posewarp::shared)
  message(FATAL_ERROR "the installed package has no posewarp::shared (libposewarp.so)")
endif()
add_executable(consumer_shared main.c)
set_target_properties(consumer_shared PROPERTIES C_STANDARD 11)
target_link_libraries(consumer_shared PRIVATE posewarp::shared)

# The ported Example1, built from the installed port kit alone (issue 14).
add_executable(instinct_example1 ${POSEWARP_EXAMPLE1})
set_target_properties(instinct_example1 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(instinct_example1 PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(instinct_example1 PRIVATE posewarp::posewarp)
