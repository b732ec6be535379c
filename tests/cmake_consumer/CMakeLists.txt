# A downstream project: finds the installed p3p and links its target.
cmake_minimum_required(VERSION 3.18)
project(p3p_consumer LANGUAGES CXX)
find_package(p3p 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE p3p::p3p)
