// OctoMap ScanGraph (.graph) binary files.
#include "FuzzSupport.h"
#include "cndt_octomap/Errors.h"
#include "cndt_octomap/io/ScanGraphSource.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cndt::fuzz::scratchFile(".graph");
  cndt::fuzz::writeInput(path, data, size);
  try {
    cndt::io::ScanGraphSource source(path);
    for (size_t i = 0; i < source.size(); ++i) source.read(i);
  } catch (const cndt::InputError&) {
  }
  return 0;
}
