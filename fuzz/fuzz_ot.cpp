// The map reader (native .ot, OctoMap's .bt and octomap::OcTree .ot),
// directly and through OctoMap's factory.
#include <octomap/AbstractOcTree.h>

#include <memory>
#include <sstream>
#include <string>

#include "cndt_octomap/ClusteredNdtOcTree.h"
#include "cndt_octomap/Errors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    std::istringstream in(bytes);
    auto tree = cndt::readClusteredNdtOcTree(in, "input");
    // A map that loads must be usable: write it back and read it again.
    std::ostringstream out;
    tree->write(out);
    std::istringstream again(out.str());
    auto reread = cndt::readClusteredNdtOcTree(again, "rewritten");
    if (!(*reread == *tree)) __builtin_trap();
  } catch (const cndt::MapFormatError&) {
  }
  // Through OctoMap's factory too -- for inputs that name our tree type:
  // other ids go to OctoMap's own readers, which are not ours to fuzz (and
  // trust their counts: OcTree's reader recurses and allocates unbounded).
  const size_t header_end = bytes.find("\ndata\n");
  if (header_end != std::string::npos &&
      bytes.substr(0, header_end + 1).find("\nid ClusteredNdtOcTree\n") != std::string::npos) {
    try {
      std::istringstream in(bytes);
      std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
    } catch (const cndt::MapFormatError&) {
    }
  }
  return 0;
}
