# A project outside qwell's tree that uses the installed package.
cmake_minimum_required(VERSION 3.21)
project(qwell_consumer LANGUAGES CXX)
find_package(qwell REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE qwell::qwell)
