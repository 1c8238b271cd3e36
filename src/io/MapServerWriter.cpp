// A 2D grid as the PGM + YAML pair ROS map_server loads (the files
// map_saver writes: trinary pixels, negate 0).

#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>

#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/OccupancyGrid.h"

namespace cndt::io {
namespace {

std::string fileNameOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A YAML double-quoted scalar, so that any file name (spaces, colons, '#')
// reads back as itself.
std::string yamlQuoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

// Ten significant digits: micrometres anywhere in the key space (+-19.6 km
// at 0.6 m), and 0.2 rather than the 0.20000000000000001 of a full round trip.
std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.10g", v);
  return text;
}

uint8_t pixelValue(GridCellState state) {
  switch (state) {
    case GridCellState::Occupied: return kPgmOccupied;
    case GridCellState::Free: return kPgmFree;
    case GridCellState::Unknown: break;
  }
  return kPgmUnknown;
}

}  // namespace

std::string mapServerYamlPath(const std::string& pgm_path) {
  const auto slash = pgm_path.find_last_of('/');
  const auto dot = pgm_path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) ||
      dot == (slash == std::string::npos ? 0 : slash + 1))
    return pgm_path + ".yaml";
  return pgm_path.substr(0, dot) + ".yaml";
}

void writeMapServerMap(const OccupancyGrid2D& grid, const std::string& pgm_path) {
  if (grid.width == 0 || grid.height == 0 || grid.cells.size() != grid.width * grid.height)
    throw std::invalid_argument("the grid is empty or its cells do not match its size");
  const std::string yaml_path = mapServerYamlPath(pgm_path);
  if (yaml_path == pgm_path) throw std::invalid_argument(pgm_path + ": the image cannot be named like its YAML");
  writeFileAtomically(pgm_path, [&](std::ostream& os) {
    char comment[160];
    std::snprintf(comment, sizeof(comment), "# cndt_octomap occupancy grid, %g m/pixel, band z %.3f to %.3f m\n",
                  grid.resolution, grid.z_min, grid.z_max);
    os << "P5\n"
       << comment
       << grid.width << " " << grid.height << "\n255\n";
    // The image's first row is the top of the map (the highest y).
    std::string row(grid.width, '\0');
    for (size_t y = grid.height; y-- > 0;) {
      for (size_t x = 0; x < grid.width; ++x) row[x] = static_cast<char>(pixelValue(grid.at(x, y)));
      os.write(row.data(), static_cast<std::streamsize>(row.size()));
    }
    if (!os) throw FileError(pgm_path, "writing the PGM image failed");
  });
  writeFileAtomically(yaml_path, [&](std::ostream& os) {
    os << "image: " << yamlQuoted(fileNameOf(pgm_path)) << "\n"
       << "mode: trinary\n"
       << "resolution: " << number(grid.resolution) << "\n"
       << "origin: [" << number(grid.origin_x) << ", " << number(grid.origin_y) << ", 0]\n"
       << "negate: 0\n"
       << "occupied_thresh: " << number(kYamlOccupiedThresh) << "\n"
       << "free_thresh: " << number(kYamlFreeThresh) << "\n";
    if (!os) throw FileError(yaml_path, "writing the map_server YAML failed");
  });
}

}  // namespace cndt::io
