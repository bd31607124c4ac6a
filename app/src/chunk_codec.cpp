#include "chunk_codec.h"

#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <tuple>

#include "app/run_log.h"

namespace b747::app::h5 {
namespace {

// HDF5's shuffle filter: byte j of element i goes to position j * elements + i.
void shuffle(const unsigned char* in, std::size_t elements, std::size_t element_size,
             unsigned char* out) {
  for (std::size_t i = 0; i < elements; ++i)
    for (std::size_t j = 0; j < element_size; ++j) out[j * elements + i] = in[i * element_size + j];
}

}  // namespace

ChunkCodec::ChunkCodec(std::size_t max_chunk_bytes, int deflate_level)
    : level_(deflate_level),
      count_log2_count_(max_chunk_bytes + 1),
      shuffled_(max_chunk_bytes),
      // a stored or Huffman block per byte plane: a few header bytes each beyond zlib's bound
      encoded_(compressBound(static_cast<uLong>(max_chunk_bytes)) + 1024) {
  if (max_chunk_bytes > UINT_MAX / 2) throw LogError("log chunk too large for one deflate call");
  for (std::size_t c = 1; c < count_log2_count_.size(); ++c) {
    const double count = static_cast<double>(c);
    count_log2_count_[c] = count * std::log2(count);
  }
  // zlib format (window 15, the default memory level), as HDF5's deflate filter inflates it.
  if (deflateInit2(&stream_, level_, Z_DEFLATED, 15, 8, strategy()) != Z_OK)
    throw LogError("zlib deflateInit2 failed");
}

ChunkCodec::~ChunkCodec() { deflateEnd(&stream_); }

double ChunkCodec::entropy_bits_per_byte(const unsigned char* bytes, std::size_t n) const {
  // four histograms, so that a run of equal bytes does not serialise on one counter
  std::array<std::array<std::uint32_t, 256>, 4> histograms{};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    ++histograms[0][bytes[i]];
    ++histograms[1][bytes[i + 1]];
    ++histograms[2][bytes[i + 2]];
    ++histograms[3][bytes[i + 3]];
  }
  for (; i < n; ++i) ++histograms[0][bytes[i]];
  // H = log2 n - (1/n) sum c log2 c
  double sum = 0.0;
  for (std::size_t symbol = 0; symbol < 256; ++symbol) {
    const std::size_t count = std::size_t{histograms[0][symbol]} + histograms[1][symbol] +
                              histograms[2][symbol] + histograms[3][symbol];
    sum += count_log2_count_[count];
  }
  const double total = static_cast<double>(n);
  return std::log2(total) - sum / total;
}

std::span<const unsigned char> ChunkCodec::encode(const void* chunk, std::size_t elements,
                                                  std::size_t element_size) {
  const std::size_t bytes = elements * element_size;
  if (bytes > shuffled_.size()) throw LogError("log chunk larger than the codec was sized for");
  const auto* in = static_cast<const unsigned char*>(chunk);
  // periodic with the element's period: every element has the first one's bytes
  const bool constant = elements > 0 && element_size <= std::tuple_size_v<decltype(ConstantChunk::element)> &&
                        std::memcmp(in + element_size, in, bytes - element_size) == 0;
  if (!constant) return deflate_shuffled(in, elements, element_size);
  for (const ConstantChunk& slot : constants_)
    if (slot.encoded_size > 0 && slot.elements == elements && slot.element_size == element_size &&
        std::memcmp(slot.element.data(), in, element_size) == 0)
      return {slot.encoded.data(), slot.encoded_size};
  const std::span<const unsigned char> encoded = deflate_shuffled(in, elements, element_size);
  if (encoded.size() > kConstantEncodedBytes) return encoded;
  ConstantChunk& slot = constants_[next_constant_];
  next_constant_ = (next_constant_ + 1) % kConstantSlots;
  std::memcpy(slot.element.data(), in, element_size);
  slot.elements = elements;
  slot.element_size = element_size;
  std::memcpy(slot.encoded.data(), encoded.data(), encoded.size());
  slot.encoded_size = encoded.size();
  return {slot.encoded.data(), slot.encoded_size};
}

std::span<const unsigned char> ChunkCodec::deflate_shuffled(const unsigned char* in, std::size_t elements,
                                                            std::size_t element_size) {
  shuffle(in, elements, element_size, shuffled_.data());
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
