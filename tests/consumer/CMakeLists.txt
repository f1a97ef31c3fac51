# An outside project that finds the installed posewarp package.
cmake_minimum_required(VERSION 3.16)
project(posewarp_consumer LANGUAGES C)
find_package(posewarp 0.1 CONFIG REQUIRED)
add_executable(consumer main.c)
set_target_properties(consumer PROPERTIES C_STANDARD 11)
target_link_libraries(consumer PRIVATE posewarp::posewarp)
