// Compiled into every target that links cndt_octomap::cndt_octomap (an
// INTERFACE source of the exported target). Its reference to
// cndt::registerTreeTypes() keeps the library in the link -- a static
// archive member would otherwise be dropped, and so would a shared library
// under -Wl,--as-needed -- and registers the tree types with OctoMap's
// factory before main(), so AbstractOcTree::read() returns a
// ClusteredNdtOcTree in any program linked with the library.
#include <cndt_octomap/RegisterTreeTypes.h>

namespace {
[[maybe_unused]] const bool cndt_octomap_tree_types_registered = (cndt::registerTreeTypes(), true);
}  // namespace
