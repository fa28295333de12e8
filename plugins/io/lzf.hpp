// LZF, the compression of PCD's binary_compressed bodies: a stream of
// literal runs (a control byte n < 32, then n + 1 bytes) and back
// references (length and distance in a control byte and one or two more).
// PCL's lzfDecompress and lzf_unpack here read the same streams; what
// lzf_pack writes, both read (a test checks it against PCL).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace ladderflow {

// False on anything that would read or write out of bounds, or that does
// not fill `out` exactly.
inline bool lzf_unpack(const unsigned char* in, std::size_t in_size, unsigned char* out, std::size_t out_size) {
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    const unsigned control = in[ip++];
    if (control < 32) {
      const std::size_t length = control + 1;
      if (ip + length > in_size || op + length > out_size) return false;
      // Most runs are short: a copy of fixed size (two vector moves) where
      // both buffers have the room, the rest of it overwritten next.
      if (ip + 32 <= in_size && op + 32 <= out_size) std::memcpy(out + op, in + ip, 32);
      else std::memcpy(out + op, in + ip, length);
      ip += length, op += length;
      continue;
    }
    std::size_t length = control >> 5;
    if (length == 7) {
      if (ip >= in_size) return false;
      length += in[ip++];
    }
    if (ip >= in_size) return false;
    const std::size_t back = ((control & 0x1f) << 8) + in[ip++] + 1;
    length += 2;
    if (back > op || op + length > out_size) return false;
    unsigned char* to = out + op;
    const unsigned char* from = to - back;
    if (back >= 8 && op + length + 8 <= out_size) {
      // Eight bytes at a time: each chunk reads only bytes already written
      // (it starts 8 or more behind), and may run up to 7 past the end.
      for (std::size_t k = 0; k < length; k += 8) std::memcpy(to + k, from + k, 8);
    } else {
      for (std::size_t k = 0; k < length; ++k) to[k] = from[k];  // overlaps: a repeated run
    }
    op += length;
  }
  return op == out_size;
}

// The most bytes lzf_pack can write for `size` bytes: incompressible data
// costs one control byte per 32.
inline std::size_t lzf_packed_bound(std::size_t size) { return size + size / 32 + 1; }

// Greedy: at each position the latest earlier one with the same three
// bytes (a hash table), taken when it lies within LZF's reach of 8192
// bytes, extended as far as LZF's longest reference (264 bytes). A point
// cloud laid out field after field repeats its exponent bytes; that is
// what this finds. Returns the bytes written to `out`, which must hold
// lzf_packed_bound(size).
inline std::size_t lzf_pack(const unsigned char* in, std::size_t size, unsigned char* out) {
  constexpr int kHashBits = 14;
  constexpr std::size_t kReach = 8192, kLongest = 264, kRun = 32;
  std::vector<std::uint32_t> latest(std::size_t(1) << kHashBits, 0);  // position + 1; 0: none yet
  auto hash = [&](std::size_t at) {
    const std::uint32_t three = (std::uint32_t(in[at]) << 16) | (std::uint32_t(in[at + 1]) << 8) | in[at + 2];
    return (three * 2654435761u) >> (32 - kHashBits);
  };
  std::size_t op = 0, literal_start = 0, ip = 0;
  auto flush_literals = [&](std::size_t end) {
    while (literal_start < end) {
      const std::size_t n = end - literal_start < kRun ? end - literal_start : kRun;
      out[op++] = static_cast<unsigned char>(n - 1);
      std::memcpy(out + op, in + literal_start, n);
      op += n, literal_start += n;
    }
  };
  while (ip + 2 < size) {
    const std::uint32_t h = hash(ip);
    const std::size_t candidate = latest[h];
    latest[h] = static_cast<std::uint32_t>(ip + 1);
    if (candidate == 0 || ip - (candidate - 1) > kReach || std::memcmp(in + candidate - 1, in + ip, 3) != 0) {
      ++ip;
      continue;
    }
    const std::size_t from = candidate - 1;
    const std::size_t most = size - ip < kLongest ? size - ip : kLongest;
    std::size_t length = 3;
    while (length < most && in[from + length] == in[ip + length]) ++length;
    flush_literals(ip);
    const std::size_t distance = ip - from - 1, code = length - 2;
    if (code < 7) {
      out[op++] = static_cast<unsigned char>((code << 5) | (distance >> 8));
    } else {
      out[op++] = static_cast<unsigned char>((7 << 5) | (distance >> 8));
      out[op++] = static_cast<unsigned char>(code - 7);
    }
    out[op++] = static_cast<unsigned char>(distance & 0xff);
    // The positions inside the match are remembered too: the next repeat
    // may begin in the middle of this one.
    for (std::size_t k = 1; k < length && ip + k + 2 < size; ++k) latest[hash(ip + k)] = static_cast<std::uint32_t>(ip + k + 1);
    ip += length;
    literal_start = ip;
  }
  flush_literals(size);
  return op;
}

}  // namespace ladderflow
