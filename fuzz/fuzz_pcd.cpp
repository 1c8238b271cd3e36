// The PCD path (header check, then PCL's reader).
#include "FuzzSupport.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/PcdSource.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cndt::fuzz::scratchFile(".pcd");
  cndt::fuzz::writeInput(path, data, size);
  try {
    cndt::io::PcdSource source(path);
    for (size_t i = 0; i < source.size(); ++i) source.read(i);
  } catch (const cndt::InputError&) {
  }
  return 0;
}
