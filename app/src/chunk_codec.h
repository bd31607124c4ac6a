// Encodes one chunk exactly as HDF5's shuffle + deflate filter pipeline would decode it, so the
// log can write chunks directly (H5Dwrite_chunk) and still be read by every HDF5 reader as an
// ordinary shuffle + gzip dataset. Why not let HDF5 compress: simulated doubles carry noise in
// their low mantissa bytes, and after the shuffle those byte planes are incompressible;
// deflate spends most of its time on them for nothing. This encoder writes such planes as
// deflate *stored* blocks and compresses only the others: at level 1 with run-length matching
// only (Z_RLE; the shuffled high bytes of slowly varying signals are runs), at higher levels
// with zlib's full LZ77 search at that level. The output is a standard zlib stream; it is
// deterministic for a given zlib.
#pragma once

#include <zlib.h>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace b747::app::h5 {

class ChunkCodec {
 public:
  // Chunks of up to max_chunk_bytes; deflate_level 1..9 for the compressible planes.
  ChunkCodec(std::size_t max_chunk_bytes, int deflate_level);
  ~ChunkCodec();
  ChunkCodec(const ChunkCodec&) = delete;
  ChunkCodec& operator=(const ChunkCodec&) = delete;

  // Shuffles `elements` elements of `element_size` bytes and deflates them; the result is
  // valid until the next call.
  std::span<const unsigned char> encode(const void* chunk, std::size_t elements,
                                        std::size_t element_size);

 private:
  int strategy() const { return level_ == 1 ? Z_RLE : Z_DEFAULT_STRATEGY; }
  // Order-0 entropy of n <= max_chunk_bytes bytes.
  double entropy_bits_per_byte(const unsigned char* bytes, std::size_t n) const;

  // A chunk of one repeated element (a surface at trim, a command never moved: 40 % of the
  // nominal flight's chunks) encodes to the same few dozen bytes every time, so the encodings of
  // the last kConstantSlots such chunks are kept (a log has one or two hundred series); one
  // longer than kConstantEncodedBytes is not.
  static constexpr std::size_t kConstantSlots = 256, kConstantEncodedBytes = 256;
  struct ConstantChunk {
    std::array<unsigned char, 16> element{};
    std::size_t element_size = 0, elements = 0;
    std::array<unsigned char, kConstantEncodedBytes> encoded{};
    std::size_t encoded_size = 0;  // 0: empty slot
  };

  std::span<const unsigned char> deflate_shuffled(const unsigned char* chunk, std::size_t elements,
                                                  std::size_t element_size);

  int level_;
  std::vector<double> count_log2_count_;  // c · log2 c for every count a plane can have
  z_stream stream_{};
  std::vector<unsigned char> shuffled_;
  std::vector<unsigned char> encoded_;
  std::array<ConstantChunk, kConstantSlots> constants_;
  std::size_t next_constant_ = 0;
};

// A byte plane whose order-0 entropy is at least this many bits per byte is stored: Huffman
// coding could shrink it by at most 1/8, and it would cost most of the compression time.
inline constexpr double kStoredPlaneEntropyBits = 7.0;

}  // namespace b747::app::h5
