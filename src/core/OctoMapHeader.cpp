#include "OctoMapHeader.h"

#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>

#include "cndt_octomap/Errors.h"

namespace cndt::detail {
namespace {

const std::string kOtFirstLine = "# Octomap OcTree file";
const std::string kBtFirstLine = "# Octomap OcTree binary file";

bool startsWith(const std::string& line, const std::string& prefix) {
  return line.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

OctoMapHeader readOctoMapHeader(std::istream& s) {
  std::string line;
  if (!std::getline(s, line))
    throw MapFormatError("empty file: not an OctoMap .ot or .bt file");
  OctoMapHeader h;
  if (startsWith(line, kBtFirstLine))
    h.binary = true;
  else if (!startsWith(line, kOtFirstLine))
    throw MapFormatError("not an OctoMap .ot or .bt file (the first line is neither \"" + kOtFirstLine +
                         "\" nor \"" + kBtFirstLine + "\")");
  const char* const kind = h.binary ? ".bt" : ".ot";
  bool data = false;
  for (int lines = 0; lines < 1000 && std::getline(s, line); ++lines) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string token;
    ls >> token;
    if (token == "data") {
      data = true;
      break;
    }
    if (token == "id") ls >> h.id;
    else if (token == "size") ls >> h.size;
    else if (token == "res") ls >> h.res;
    if (ls.fail()) throw MapFormatError(std::string("malformed ") + kind + " header line \"" + line + "\"");
  }
  if (!data) throw MapFormatError(std::string("truncated ") + kind + " header (no \"data\" line)");
  if (h.id.empty()) throw MapFormatError(std::string(kind) + " header has no tree id");
  if (!(h.res > 0.0) || !std::isfinite(h.res))
    throw MapFormatError(std::string(kind) + " header has an invalid resolution");
  return h;
}

void writeOctoMapHeader(std::ostream& s, bool binary, const std::string& id, unsigned long long size,
                        double res) {
  s << (binary ? kBtFirstLine : kOtFirstLine)
    << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n";
  s << "id " << id << "\n";
  s << "size " << size << "\n";
  s << "res " << res << "\n";
  s << "data\n";
}

}  // namespace cndt::detail
