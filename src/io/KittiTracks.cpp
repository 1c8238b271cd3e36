#include "cndt_octomap/io/KittiTracks.h"

#include <string_view>
#include <vector>

#include "LineReader.h"
#include "TextNumbers.h"
#include "cndt_octomap/Errors.h"

namespace cndt::io {
namespace {

std::vector<std::string_view> splitCommas(std::string_view line) {
  std::vector<std::string_view> out;
  for (;;) {
    const size_t comma = line.find(',');
    out.push_back(detail::trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return out;
    line.remove_prefix(comma + 1);
  }
}

}  // namespace

std::map<uint16_t, std::string> readTrackNames(const std::string& path) {
  detail::LineReader reader(path);
  std::string_view line;
  if (!reader.next(line)) throw InputError(path, "is empty (expected a header line track_id,kitti_type,...)");
  const auto header = splitCommas(line);
  size_t id_col = header.size(), type_col = header.size();
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "track_id") id_col = i;
    if (header[i] == "kitti_type") type_col = i;
  }
  if (id_col == header.size() || type_col == header.size())
    throw InputError(path, "line 1: the header lacks a track_id or kitti_type column");
  std::map<uint16_t, std::string> names;
  while (reader.next(line)) {
    if (detail::trim(line).empty()) continue;
    const auto fields = splitCommas(line);
    const std::string where = "line " + std::to_string(reader.lineNumber()) + ": ";
    double id = -1.0;
    if (fields.size() != header.size() || !detail::parseDouble(fields[id_col], id) || !(id >= 0.0) ||
        id > 65534.0 || id != static_cast<double>(static_cast<long>(id)))
      throw InputError(path, where + "expected " + std::to_string(header.size()) +
                                 " comma-separated fields with an integer track_id in 0..65534");
    const long track = static_cast<long>(id);
    names[static_cast<uint16_t>(track + 1)] = std::string(fields[type_col]) + " (track " + std::to_string(track) + ")";
  }
  return names;
}

}  // namespace cndt::io
