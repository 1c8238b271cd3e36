#pragma once
// Registration of the library's tree types with OctoMap's AbstractOcTree
// factory, so that AbstractOcTree::read() returns a ClusteredNdtOcTree.
//
// The library registers itself when it is loaded. A program that never
// names the type can lose that: a static link drops the object file, and
// `-Wl,--as-needed` drops the shared library. The exported CMake target
// compiles a call to registerTreeTypes() into every consumer
// (share/cndt_octomap/cndt_octomap_register.cpp), which prevents both.
// Programs built without CMake can call it once themselves.

namespace cndt {

/// Idempotent and thread-safe.
void registerTreeTypes();

}  // namespace cndt
