// Occupied cells as PCD. PCL writes the header (so the file is what PCL's
// own writer produces for this PCLPointCloud2); the data goes through
// writeFileAtomically, which PCL's file-name writers cannot do.

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <cstring>
#include <ostream>

#include "cndt_octomap/AtomicFile.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/CellCloudExport.h"

namespace cndt::io {
namespace {

constexpr uint32_t kPointStep = 24;  // x y z label cluster occupancy, 4 bytes each

pcl::PCLPointCloud2 cellCloud(const std::vector<CellPoint>& cells) {
  pcl::PCLPointCloud2 cloud;
  auto field = [&](const char* name, uint32_t offset, uint8_t type) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    cloud.fields.push_back(f);
  };
  using F = pcl::PCLPointField;
  field("x", 0, F::FLOAT32);
  field("y", 4, F::FLOAT32);
  field("z", 8, F::FLOAT32);
  field("label", 12, F::UINT32);
  field("cluster", 16, F::UINT32);
  field("occupancy", 20, F::FLOAT32);
  cloud.width = static_cast<uint32_t>(cells.size());
  cloud.height = 1;
  cloud.point_step = kPointStep;
  cloud.row_step = kPointStep * cloud.width;
  cloud.is_dense = true;
  cloud.is_bigendian = false;
  cloud.data.resize(static_cast<size_t>(cloud.row_step));
  uint8_t* out = cloud.data.data();
  for (const CellPoint& p : cells) {
    std::memcpy(out + 0, &p.x, 4);
    std::memcpy(out + 4, &p.y, 4);
    std::memcpy(out + 8, &p.z, 4);
    std::memcpy(out + 12, &p.label, 4);
    std::memcpy(out + 16, &p.cluster, 4);
    std::memcpy(out + 20, &p.occupancy, 4);
    out += kPointStep;
  }
  return cloud;
}

}  // namespace

void writeCellsPcd(const std::string& path, const std::vector<CellPoint>& cells, CloudEncoding encoding) {
  const pcl::PCLPointCloud2 cloud = cellCloud(cells);
  pcl::PCDWriter writer;
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  writeFileAtomically(path, [&](std::ostream& os) {
    if (encoding == CloudEncoding::Binary) {
      os << writer.generateHeaderBinary(cloud, origin, orientation) << "DATA binary\n";
      os.write(reinterpret_cast<const char*>(cloud.data.data()), static_cast<std::streamsize>(cloud.data.size()));
    } else {
      os << writer.generateHeaderASCII(cloud, origin, orientation) << "DATA ascii\n";
      char row[160];
      for (const CellPoint& p : cells) {
        std::snprintf(row, sizeof(row), "%.9g %.9g %.9g %u %u %.9g\n", p.x, p.y, p.z, p.label, p.cluster,
                      static_cast<double>(p.occupancy));
        os << row;
      }
    }
    if (!os) throw FileError(path, "writing the PCD file failed");
  });
}

}  // namespace cndt::io
