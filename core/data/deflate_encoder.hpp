#pragma once
// A fast deflate (RFC 1951) encoder in a zlib wrapper (RFC 1950), made for the rows of rendered
// camera frames: it looks for a repeat only at two distances, the previous pixel and the same
// pixel one row up, which is where flat sky, road and wall areas repeat, instead of searching a
// hash chain as zlib does; the tokens are then written as one block with Huffman codes built for
// them. On the recorder's 300 x 180 frames this is about three times faster than libpng at zlib
// level 1, for files about as small. Lossless like any deflate: any inflater reads it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace e2e::data {

// Appends the zlib stream of `data` to `out`. `pixel` and `row` are the two match distances in
// bytes (e.g. 3 and 1 + 3 * width for filtered RGB rows); both must be at least 1.
void deflate_rows(const std::uint8_t* data, std::size_t size, std::size_t pixel, std::size_t row,
                  std::vector<std::uint8_t>& out);

// zlib's Adler-32 of data, starting from 1.
std::uint32_t adler32(const std::uint8_t* data, std::size_t size);

}  // namespace e2e::data
