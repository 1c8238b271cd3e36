# A tiny project that uses the installed package, as a user's would.
cmake_minimum_required(VERSION 3.16)
project(cndt_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cndt_octomap REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cndt_octomap::cndt_octomap)
# Even with --as-needed the installed target keeps the tree type registered.
target_link_options(consumer PRIVATE -Wl,--as-needed)

# A program written for octomap::OcTree, built on OcTree and on the
# ClusteredNdtOcTree (OctoMap mode) by changing its tree type only.
add_executable(octree_program_octree octree_program.cpp)
target_link_libraries(octree_program_octree PRIVATE octomap octomath)
add_executable(octree_program_swapped octree_program.cpp)
target_compile_definitions(octree_program_swapped PRIVATE CNDT_SWAPPED)
target_link_libraries(octree_program_swapped PRIVATE cndt_octomap::cndt_octomap)
