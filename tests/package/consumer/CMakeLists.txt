# A project outside the tree that uses the installed heli-adrc package as any other would.
cmake_minimum_required(VERSION 3.22)
project(heli_adrc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(heli-adrc 0.1 REQUIRED)
add_executable(one_adrc_step main.cpp)
target_link_libraries(one_adrc_step PRIVATE heli::config heli::run heli::control)
