# A project outside the tree that uses the installed library, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(clothsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(clothsim 1.0 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE clothsim::core)
