// The cloud reader (io.read_cloud) on arbitrary bytes, as a PCD file
// (ascii, binary, binary_compressed) or a PLY file, by the extension the
// build gives: LADDERFLOW_FUZZ_EXTENSION.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "cloud_file.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ladderflow::fuzz::write_input(data, size, LADDERFLOW_FUZZ_EXTENSION);
  try {
    std::size_t dropped = 0;
    const ladderflow::PointCloud cloud = ladderflow::read_cloud_file(path, dropped);
    if (cloud.has_normals() && cloud.normals.size() != cloud.points.size()) std::abort();
  } catch (const std::runtime_error& error) {
    ladderflow::fuzz::require_named(error, path);
  }
  return 0;
}
