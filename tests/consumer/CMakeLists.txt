# A tiny project that uses the installed package, as a user's would.
cmake_minimum_required(VERSION 3.16)
project(cndt_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cndt_octomap REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cndt_octomap::cndt_octomap)
# Even with --as-needed the installed target keeps the tree type registered.
target_link_options(consumer PRIVATE -Wl,--as-needed)
