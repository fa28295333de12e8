// A cloud file on arbitrary bytes, as a PCD file (ascii, binary,
// binary_compressed) or a PLY file (ascii, binary little or big endian, any
// property type, faces), by the extension the build gives:
// LADDERFLOW_FUZZ_EXTENSION. Each input goes through every node that reads
// such a file, by the functions the nodes call:
//   - io.read_cloud: read_cloud_file;
//   - io.read_model: read_model_points, which for a PLY file also reads the
//     face element and samples the mesh (a path read_cloud_file never takes),
//     and for a cloud estimates normals;
//   - io.read_cloud_pcl (PCD): pcd_header_problem, its guard in front of
//     PCL's reader (PCL's reader itself is not fuzzed here).
// A PCD file of more than 64 KiB is read by a path of its own (the header
// from the first 64 KiB, a body of bare x y z straight into the points),
// which inputs of at most -max_len=65536 bytes never take: each PCD input
// is read once more with zero bytes after it, past that size.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "cloud_file.hpp"
#include "fuzz_input.hpp"
#include "mesh_file.hpp"
#include "pcd_header_check.hpp"

namespace {

bool is_pcd() { return std::string(LADDERFLOW_FUZZ_EXTENSION) == ".pcd"; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ladderflow::fuzz::write_input(data, size, LADDERFLOW_FUZZ_EXTENSION);
  try {
    std::size_t dropped = 0;
    const ladderflow::PointCloud cloud = ladderflow::read_cloud_file(path, dropped);
    if (cloud.has_normals() && cloud.normals.size() != cloud.points.size()) std::abort();
    for (const auto& p : cloud.points)
      if (!p.allFinite()) std::abort();  // read_cloud_file drops them
  } catch (const std::runtime_error& error) {
    ladderflow::fuzz::require_named(error, path);
  }
  try {
    std::string how;
    const ladderflow::PointCloud model = ladderflow::read_model_points(path, 64, 1, how);
    if (model.normals.size() != model.points.size()) std::abort();
    for (const auto& p : model.points)
      if (!p.allFinite()) std::abort();  // a model point the matching stages cannot use
  } catch (const std::runtime_error& error) {
    ladderflow::fuzz::require_named(error, path);
  }
  if (is_pcd()) {
    // A problem is returned as words (the caller names the file); it must
    // only not crash, hang or throw.
    (void)ladderflow::pcd_header_problem(path);
    const std::string padded = ladderflow::fuzz::write_input(data, size, ".padded.pcd", (1 << 16) + 1);
    try {
      std::size_t dropped = 0;
      (void)ladderflow::read_cloud_file(padded, dropped);
    } catch (const std::runtime_error& error) {
      ladderflow::fuzz::require_named(error, padded);
    }
  }
  return 0;
}
