// objects.csv / boxes.csv: writing and parsing (columns in GroundTruth.h).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/sim/GroundTruth.h"

namespace cndt::sim {
namespace {

const char* const kObjectsHeader =
    "instance,class_id,class_name,motion,status,first_scan,last_scan,length,width,height";
const char* const kBoxesHeader = "scan,instance,cx,cy,cz,length,width,height,yaw";

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
std::string metres(double v) { return format("%.4f", v); }

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// Reads a CSV file whose first line must be `header`; returns the data rows
/// split into fields, each checked to have the header's column count.
std::vector<std::vector<std::string>> readTable(const std::string& path, const std::string& header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the ground-truth file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "empty file, expected the header line '" + header + "'");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != header) throw InputError(path, "line 1: expected the header '" + header + "', found '" + line + "'");
  const size_t columns = splitCsv(header).size();
  std::vector<std::vector<std::string>> rows;
  for (size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto fields = splitCsv(line);
    if (fields.size() != columns)
      throw InputError(path, "line " + std::to_string(number) + ": expected " + std::to_string(columns) +
                                 " fields, found " + std::to_string(fields.size()));
    rows.push_back(std::move(fields));
  }
  if (in.bad()) throw InputError(path, "read error");
  return rows;
}

/// Field parsers that name the file, line and column on failure.
struct FieldReader {
  const std::string& path;
  size_t line;

  [[noreturn]] void fail(const std::string& column, const std::string& text, const char* what) const {
    throw InputError(path, "line " + std::to_string(line) + ": column " + column + ": '" + text + "' is not " + what);
  }
  long integer(const std::string& text, const std::string& column, long lo, long hi) const {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi) fail(column, text, "a valid integer");
    return v;
  }
  double number(const std::string& text, const std::string& column) const {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v)) fail(column, text, "a finite number");
    return v;
  }
};

}  // namespace

void writeGroundTruth(const GroundTruth& truth, const std::string& sequence_dir) {
  writeFileAtomically(sequence_dir + "/objects.csv", [&](std::ostream& os) {
    os << kObjectsHeader << '\n';
    for (const auto& o : truth.objects)
      os << o.instance << ',' << o.class_id << ',' << o.class_name << ',' << motionName(o.motion) << ','
         << statusName(o.status) << ',' << o.first_scan << ',' << o.last_scan << ',' << metres(o.length) << ','
         << metres(o.width) << ',' << metres(o.height) << '\n';
  });
  writeFileAtomically(sequence_dir + "/boxes.csv", [&](std::ostream& os) {
    os << kBoxesHeader << '\n';
    for (const auto& b : truth.boxes)
      os << b.scan << ',' << b.instance << ',' << metres(b.centre.x()) << ',' << metres(b.centre.y()) << ','
         << metres(b.centre.z()) << ',' << metres(b.length) << ',' << metres(b.width) << ',' << metres(b.height)
         << ',' << format("%.6f", b.yaw) << '\n';
  });
}

GroundTruth readGroundTruth(const std::string& sequence_dir) {
  GroundTruth truth;
  const std::string objects_path = sequence_dir + "/objects.csv";
  const auto object_rows = readTable(objects_path, kObjectsHeader);
  for (size_t i = 0; i < object_rows.size(); ++i) {
    const auto& f = object_rows[i];
    const FieldReader r{objects_path, i + 2};
    ObjectRecord o;
    o.instance = static_cast<uint16_t>(r.integer(f[0], "instance", 1, 65535));
    o.class_id = static_cast<uint16_t>(r.integer(f[1], "class_id", 0, 65535));
    o.class_name = f[2];
    if (f[3] == "static")
      o.motion = ObjectMotion::Static;
    else if (f[3] == "moving")
      o.motion = ObjectMotion::Moving;
    else
      r.fail("motion", f[3], "static or moving");
    if (f[4] == "static")
      o.status = ObjectStatus::Static;
    else if (f[4] == "moving")
      o.status = ObjectStatus::Moving;
    else if (f[4] == "left")
      o.status = ObjectStatus::Left;
    else if (f[4] == "arrived")
      o.status = ObjectStatus::Arrived;
    else
      r.fail("status", f[4], "static, moving, left or arrived");
    o.first_scan = r.integer(f[5], "first_scan", -1, 1L << 40);
    o.last_scan = r.integer(f[6], "last_scan", -1, 1L << 40);
    o.length = r.number(f[7], "length");
    o.width = r.number(f[8], "width");
    o.height = r.number(f[9], "height");
    if (!truth.objects.empty() && o.instance <= truth.objects.back().instance)
      throw InputError(objects_path, "line " + std::to_string(i + 2) + ": instances must be unique and increasing");
    truth.objects.push_back(std::move(o));
  }

  const std::string boxes_path = sequence_dir + "/boxes.csv";
  const auto box_rows = readTable(boxes_path, kBoxesHeader);
  truth.boxes.reserve(box_rows.size());
  for (size_t i = 0; i < box_rows.size(); ++i) {
    const auto& f = box_rows[i];
    const FieldReader r{boxes_path, i + 2};
    BoxRecord b;
    b.scan = r.integer(f[0], "scan", -1, 1L << 40);
    b.instance = static_cast<uint16_t>(r.integer(f[1], "instance", 1, 65535));
    b.centre = {r.number(f[2], "cx"), r.number(f[3], "cy"), r.number(f[4], "cz")};
    b.length = r.number(f[5], "length");
    b.width = r.number(f[6], "width");
    b.height = r.number(f[7], "height");
    b.yaw = r.number(f[8], "yaw");
    if (!truth.findObject(b.instance))
      throw InputError(boxes_path, "line " + std::to_string(i + 2) + ": instance " + std::to_string(b.instance) +
                                       " is not listed in objects.csv");
    truth.boxes.push_back(b);
  }
  return truth;
}

}  // namespace cndt::sim
