// The simulator's scene reader (`ladderflow simulate SCENE.yaml`) on
// arbitrary text.
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "fuzz_input.hpp"
#include "scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz_scene.yaml";
  try {
    ladderflow::sim::parse_scene(std::string(reinterpret_cast<const char*>(data), size), file);
  } catch (const std::runtime_error& error) {
    // The scene reader lets yaml-cpp's own conversion errors through
    // ("bad conversion", without the file): a known finding, reported once
    // so that the run goes on looking for crashes.
    static bool reported = false;
    const std::string message = error.what();
    if (message.find(file) == std::string::npos && !reported) {
      reported = true;
      std::fprintf(stderr, "finding: an error without the file name: %s\n", message.c_str());
    }
  }
  return 0;
}
