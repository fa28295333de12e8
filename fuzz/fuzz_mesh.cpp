// The model reader (io.read_model) on arbitrary bytes, as an STL or OBJ
// mesh by the extension the build gives (LADDERFLOW_FUZZ_EXTENSION),
// sampled to a few points as the ladder graphs do with many.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_input.hpp"
#include "mesh_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ladderflow::fuzz::write_input(data, size, LADDERFLOW_FUZZ_EXTENSION);
  try {
    std::string how;
    const ladderflow::PointCloud model = ladderflow::read_model_points(path, 64, 1, how);
    for (const auto& p : model.points)
      if (!p.allFinite()) std::abort();  // a model point the matching stages cannot use
  } catch (const std::runtime_error& error) {
    ladderflow::fuzz::require_named(error, path);
  }
  return 0;
}
