// Plain x y z scans; the first byte picks plain text or bzip2.
#include "FuzzSupport.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/XyzSource.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string path = cndt::fuzz::scratchFile((data[0] & 1) ? ".dat.bz2" : ".dat");
  cndt::fuzz::writeInput(path, data + 1, size - 1);
  try {
    cndt::io::XyzSource(path).read(0);
  } catch (const cndt::InputError&) {
  }
  return 0;
}
