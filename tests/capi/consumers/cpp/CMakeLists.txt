# A project outside the dancenet tree that uses an installed dancenet, shared or static,
# through find_package(DanceNet), C and C++ API (tests/capi/install_test.cpp configures it with
# CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.22)
project(dance_cpp LANGUAGES CXX)
find_package(DanceNet 0.1 REQUIRED)
add_executable(dance_cpp dance_cpp.cpp)
target_link_libraries(dance_cpp PRIVATE DanceNet::dancenet)
