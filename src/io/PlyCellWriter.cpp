// Occupied cells as PLY (the Stanford polygon format, vertices only).

#include <cstdio>
#include <cstring>
#include <ostream>

#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/CellCloudExport.h"

namespace cndt::io {
namespace {

// Little-endian whatever the host is, as the header declares.
void putU32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}
void putF32(std::string& out, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  putU32(out, v);
}

}  // namespace

void writeCellsPly(const std::string& path, const std::vector<CellPoint>& cells, CloudEncoding encoding) {
  const bool binary = encoding == CloudEncoding::Binary;
  writeFileAtomically(path, [&](std::ostream& os) {
    os << "ply\n"
       << "format " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
       << "comment occupied cells of a cndt_octomap map: NDT mean, SemanticKITTI label "
          "(class | instance << 16), cluster id (0 = none), occupancy probability\n"
       << "element vertex " << cells.size() << "\n"
       << "property float x\nproperty float y\nproperty float z\n"
       << "property uint label\nproperty uint cluster\nproperty float occupancy\n"
       << "end_header\n";
    if (binary) {
      std::string block;
      block.reserve(cells.size() * 24);
      for (const CellPoint& p : cells) {
        putF32(block, p.x);
        putF32(block, p.y);
        putF32(block, p.z);
        putU32(block, p.label);
        putU32(block, p.cluster);
        putF32(block, p.occupancy);
      }
      os.write(block.data(), static_cast<std::streamsize>(block.size()));
    } else {
      char row[160];
      for (const CellPoint& p : cells) {
        std::snprintf(row, sizeof(row), "%.9g %.9g %.9g %u %u %.9g\n", p.x, p.y, p.z, p.label, p.cluster,
                      static_cast<double>(p.occupancy));
        os << row;
      }
    }
    if (!os) throw FileError(path, "writing the PLY file failed");
  });
}

}  // namespace cndt::io
