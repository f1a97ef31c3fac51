# The stick-man demo: in-tree (the root CMakeLists adds it) or standalone
# against an installed posewarp (find_package).
cmake_minimum_required(VERSION 3.16)
project(posewarp_demo LANGUAGES CXX)
if(NOT TARGET posewarp::posewarp)
  find_package(posewarp 0.2 CONFIG REQUIRED)
endif()
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
find_path(POSEWARP_GLM_DIR glm/glm.hpp REQUIRED)
find_path(POSEWARP_STB_DIR stb/stb_image_write.h REQUIRED)

add_executable(posewarp_demo main.cpp)
set_target_properties(posewarp_demo PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(posewarp_demo SYSTEM PRIVATE ${POSEWARP_GLM_DIR} ${POSEWARP_STB_DIR})
target_compile_options(posewarp_demo PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(posewarp_demo PRIVATE posewarp::posewarp glfw OpenGL::GL)

# The checker: reads the headless frames and the dump and compares them with the library.
add_executable(posewarp_demo_check check.cpp)
set_target_properties(posewarp_demo_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(posewarp_demo_check SYSTEM PRIVATE ${POSEWARP_GLM_DIR} ${POSEWARP_STB_DIR})
target_compile_options(posewarp_demo_check PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(posewarp_demo_check PRIVATE posewarp::posewarp)
