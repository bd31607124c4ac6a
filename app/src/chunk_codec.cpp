#include "chunk_codec.h"

#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "app/run_log.h"

namespace b747::app::h5 {
namespace {

double entropy_bits_per_byte(const unsigned char* bytes, std::size_t n) {
  std::array<std::uint32_t, 256> histogram{};
  for (std::size_t i = 0; i < n; ++i) ++histogram[bytes[i]];
  double bits = 0.0;
  const double total = static_cast<double>(n);
  for (const std::uint32_t count : histogram) {
    if (count == 0) continue;
    const double c = static_cast<double>(count);
    bits -= c * std::log2(c / total);
  }
  return bits / total;
}

// HDF5's shuffle filter: byte j of element i goes to position j * elements + i.
void shuffle(const unsigned char* in, std::size_t elements, std::size_t element_size,
             unsigned char* out) {
  for (std::size_t i = 0; i < elements; ++i)
    for (std::size_t j = 0; j < element_size; ++j) out[j * elements + i] = in[i * element_size + j];
}

}  // namespace

ChunkCodec::ChunkCodec(std::size_t max_chunk_bytes, int deflate_level)
    : level_(deflate_level),
      shuffled_(max_chunk_bytes),
      // a stored or Huffman block per byte plane: a few header bytes each beyond zlib's bound
      encoded_(compressBound(static_cast<uLong>(max_chunk_bytes)) + 1024) {
  if (max_chunk_bytes > UINT_MAX / 2) throw LogError("log chunk too large for one deflate call");
  // zlib format (window 15, the default memory level), as HDF5's deflate filter inflates it.
  if (deflateInit2(&stream_, level_, Z_DEFLATED, 15, 8, strategy()) != Z_OK)
    throw LogError("zlib deflateInit2 failed");
}

ChunkCodec::~ChunkCodec() { deflateEnd(&stream_); }

std::span<const unsigned char> ChunkCodec::encode(const void* chunk, std::size_t elements,
                                                  std::size_t element_size) {
  const std::size_t bytes = elements * element_size;
  if (bytes > shuffled_.size()) throw LogError("log chunk larger than the codec was sized for");
  shuffle(static_cast<const unsigned char*>(chunk), elements, element_size, shuffled_.data());
  if (deflateReset(&stream_) != Z_OK) throw LogError("zlib deflateReset failed");
  stream_.next_out = encoded_.data();
  stream_.avail_out = static_cast<uInt>(encoded_.size());
  int level = -1;  // the level the stream is at; deflateParams only when it changes
  for (std::size_t plane = 0; plane < element_size; ++plane) {
    unsigned char* first = shuffled_.data() + plane * elements;
    const int wanted = entropy_bits_per_byte(first, elements) >= kStoredPlaneEntropyBits ? 0 : level_;
    if (wanted != level && deflateParams(&stream_, wanted, strategy()) != Z_OK)
      throw LogError("zlib deflateParams failed");
    level = wanted;
    stream_.next_in = first;
    stream_.avail_in = static_cast<uInt>(elements);
    const bool last = plane + 1 == element_size;
    const int result = deflate(&stream_, last ? Z_FINISH : Z_NO_FLUSH);
    if (result != (last ? Z_STREAM_END : Z_OK) || stream_.avail_in != 0)
      throw LogError("zlib deflate failed");
  }
  return {encoded_.data(), static_cast<std::size_t>(stream_.total_out)};
}

}  // namespace b747::app::h5
