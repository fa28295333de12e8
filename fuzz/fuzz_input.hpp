// What every fuzz target shares: the input as a file for the readers that
// take paths, and the one rule an error must follow to count as handled.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace ladderflow::fuzz {

// The readers take paths: each input is written to a file in /dev/shm (RAM,
// so millions of writes wear no disk), one per process and extension
// (scripts/fuzz.sh removes /dev/shm/ladderflow-fuzz-<pid>.* after a run).
// With `pad_to`, zero bytes follow the input up to that size.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& extension,
                               std::size_t pad_to = 0) {
  const std::string path = "/dev/shm/ladderflow-fuzz-" + std::to_string(::getpid()) + extension;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  static const char zeros[4096] = {};
  for (std::size_t at = size; at < pad_to;) {
    const std::size_t n = pad_to - at < sizeof zeros ? pad_to - at : sizeof zeros;
    if (std::fwrite(zeros, 1, n, file) != n) std::abort();
    at += n;
  }
  std::fclose(file);
  return path;
}

// A rejected input is fine only when the message names the file, as every
// error of ladderflow must (docs/cli.md); anything else (a library's bare
// exception leaking through) is reported as a finding by aborting.
inline void require_named(const std::exception& error, const std::string& file) {
  const std::string message = error.what();
  if (message.find(file) != std::string::npos) return;
  std::fprintf(stderr, "error without the file name '%s': %s\n", file.c_str(), message.c_str());
  std::abort();
}

}  // namespace ladderflow::fuzz
