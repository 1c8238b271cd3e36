// KITTI readers: the first byte picks .bin, .label, poses.txt or calib.txt.
#include "FuzzSupport.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/KittiFormat.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string path = cndt::fuzz::scratchFile(".kitti");
  cndt::fuzz::writeInput(path, data + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: cndt::io::readKittiBin(path); break;
      case 1: cndt::io::readKittiLabels(path, static_cast<long long>(data[0] / 4)); break;
      case 2: cndt::io::readKittiPoses(path); break;
      default: cndt::io::readKittiCalib(path); break;
    }
  } catch (const cndt::InputError&) {
  }
  return 0;
}
