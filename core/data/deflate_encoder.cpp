#include "core/data/deflate_encoder.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <queue>

#include "core/base/error.hpp"

namespace e2e::data {
namespace {

constexpr int kMinMatch = 3, kMaxMatch = 258;
constexpr std::size_t kMaxDistance = 32768;
constexpr int kLitLenCodes = 286, kDistCodes = 30, kCodeLengthCodes = 19;
constexpr int kEndOfBlock = 256;

constexpr std::array<int, 29> kLengthBase = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                             15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                             67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<int, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                              2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<int, 30> kDistBase = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<int, 30> kDistExtra = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                            6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order in which the code-length code's lengths are stored (RFC 1951 3.2.7).
constexpr std::array<int, kCodeLengthCodes> kCodeLengthOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                                11, 4,  12, 3, 13, 2, 14, 1, 15};

// Length symbol (257..285) of each match length.
struct LengthTable {
  std::array<std::uint16_t, kMaxMatch + 1> symbol{};
  LengthTable() {
    for (int s = 0; s < 29; ++s) {
      const int last = s + 1 < 29 ? kLengthBase[static_cast<std::size_t>(s) + 1] - 1 : kMaxMatch;
      for (int len = kLengthBase[static_cast<std::size_t>(s)]; len <= last; ++len)
        symbol[static_cast<std::size_t>(len)] = static_cast<std::uint16_t>(257 + s);
    }
  }
};
const LengthTable kLengths;

int distance_code(std::size_t d) {
  int s = 0;
  while (s + 1 < kDistCodes &&
         static_cast<std::size_t>(kDistBase[static_cast<std::size_t>(s) + 1]) <= d)
    ++s;
  return s;
}

// Writes bits least significant first, as deflate packs them.
class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* out) : out_(out) {}
  void put(std::uint32_t bits, int count) {
    acc_ |= static_cast<std::uint64_t>(bits) << filled_;
    filled_ += count;
    if (filled_ >= 32) {
      const std::uint32_t low = static_cast<std::uint32_t>(acc_);
      std::memcpy(out_, &low, 4);  // little-endian, as every target of this project
      out_ += 4;
      acc_ >>= 32;
      filled_ -= 32;
    }
  }
  std::uint8_t* finish() {  // pads to a whole byte
    while (filled_ > 0) {
      *out_++ = static_cast<std::uint8_t>(acc_);
      acc_ >>= 8;
      filled_ -= 8;
    }
    return out_;
  }

 private:
  std::uint8_t* out_;
  std::uint64_t acc_ = 0;
  int filled_ = 0;
};

// Huffman code lengths no longer than `limit` for the frequencies. At least two symbols get a
// code (an inflater wants a complete code), so rare alphabets borrow symbols 0 and 1.
void code_lengths(std::vector<std::uint32_t> freq, int limit, std::vector<std::uint8_t>& lengths) {
  const std::size_t n = freq.size();
  int used = 0;
  for (std::uint32_t f : freq) used += f > 0 ? 1 : 0;
  for (std::size_t s = 0; used < 2 && s < n; ++s)
    if (freq[s] == 0) {
      freq[s] = 1;
      ++used;
    }
  lengths.assign(n, 0);
  while (true) {
    // Leaves 0..n-1, inner nodes after them; parent links give each leaf's depth.
    using Node = std::pair<std::uint64_t, int>;  // weight, index
    std::priority_queue<Node, std::vector<Node>, std::greater<>> heap;
    std::vector<int> parent(2 * n, -1);
    for (std::size_t s = 0; s < n; ++s)
      if (freq[s] > 0) heap.emplace(freq[s], static_cast<int>(s));
    int next = static_cast<int>(n);
    while (heap.size() > 1) {
      const Node a = heap.top();
      heap.pop();
      const Node b = heap.top();
      heap.pop();
      parent[static_cast<std::size_t>(a.second)] = parent[static_cast<std::size_t>(b.second)] =
          next;
      heap.emplace(a.first + b.first, next++);
    }
    int longest = 0;
    for (std::size_t s = 0; s < n; ++s) {
      if (freq[s] == 0) continue;
      int depth = 0;
      for (int p = parent[s]; p >= 0; p = parent[static_cast<std::size_t>(p)]) ++depth;
      lengths[s] = static_cast<std::uint8_t>(depth);
      longest = std::max(longest, depth);
    }
    if (longest <= limit) return;
    for (std::uint32_t& f : freq)  // flatten the distribution and try again
      if (f > 0) f = (f + 1) / 2;
  }
}

// Canonical codes for the lengths (RFC 1951 3.2.2), bit-reversed for the LSB-first writer.
void canonical_codes(const std::vector<std::uint8_t>& lengths, std::vector<std::uint32_t>& codes) {
  std::array<std::uint32_t, 16> count{}, next{};
  for (std::uint8_t l : lengths) ++count[l];
  count[0] = 0;
  std::uint32_t code = 0;
  for (std::size_t bits = 1; bits < 16; ++bits) {
    code = (code + count[bits - 1]) << 1;
    next[bits] = code;
  }
  codes.assign(lengths.size(), 0);
  for (std::size_t s = 0; s < lengths.size(); ++s) {
    const int len = lengths[s];
    if (len == 0) continue;
    std::uint32_t c = next[static_cast<std::size_t>(len)]++, reversed = 0;
    for (int b = 0; b < len; ++b, c >>= 1) reversed = (reversed << 1) | (c & 1);
    codes[s] = reversed;
  }
}

// Bytes that match at `a` and `b`, up to `limit`.
std::size_t match_length(const std::uint8_t* a, const std::uint8_t* b, std::size_t limit) {
  std::size_t n = 0;
  while (n + 8 <= limit) {
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, a + n, 8);
    std::memcpy(&y, b + n, 8);
    if (x != y) return n + static_cast<std::size_t>(__builtin_ctzll(x ^ y) / 8);
    n += 8;
  }
  while (n < limit && a[n] == b[n]) ++n;
  return n;
}

// A token: a literal byte (< 256), or a match: kMatchFlag | length << 1 | which distance.
constexpr std::uint32_t kMatchFlag = 1u << 31;

}  // namespace

std::uint32_t adler32(const std::uint8_t* data, std::size_t size) {
  constexpr std::uint32_t kMod = 65521;
  std::uint32_t a = 1, b = 0;
  while (size > 0) {
    std::size_t chunk = std::min<std::size_t>(size, 5552);  // no overflow before the modulo
    size -= chunk;
    // Blocks of 16: b grows by 16 a plus the bytes weighted 16..1, a by their sum.
    for (; chunk >= 16; chunk -= 16, data += 16) {
      std::uint32_t sum = 0, weighted = 0;
      for (int j = 0; j < 16; ++j) {
        sum += data[j];
        weighted += static_cast<std::uint32_t>(16 - j) * data[j];
      }
      b += 16 * a + weighted;
      a += sum;
    }
    for (; chunk > 0; --chunk) {
      a += *data++;
      b += a;
    }
    a %= kMod;
    b %= kMod;
  }
  return (b << 16) | a;
}

void deflate_rows(const std::uint8_t* data, std::size_t size, std::size_t pixel, std::size_t row,
                  std::vector<std::uint8_t>& out) {
  require(pixel >= 1 && row >= 1, "deflate: match distances must be at least 1");
  const std::array<std::size_t, 2> distance = {std::min(pixel, kMaxDistance),
                                               std::min(row, kMaxDistance)};

  // Tokens and their symbol counts.
  thread_local std::vector<std::uint32_t> tokens;  // reused: no page faults per image
  tokens.clear();
  std::vector<std::uint32_t> lit_freq(kLitLenCodes, 0), dist_freq(kDistCodes, 0);
  const std::array<int, 2> dist_code = {distance_code(distance[0]), distance_code(distance[1])};
  std::size_t i = 0;
  while (i < size) {
    const std::size_t limit = std::min<std::size_t>(size - i, kMaxMatch);
    std::size_t best = 0;
    int which = 0;
    for (int k = 0; k < 2; ++k) {
      const std::size_t d = distance[static_cast<std::size_t>(k)];
      if (d > i || limit < kMinMatch) continue;
      const std::size_t len = match_length(data + i, data + i - d, limit);
      if (len > best) {
        best = len;
        which = k;
      }
    }
    if (best >= kMinMatch) {
      tokens.push_back(kMatchFlag | static_cast<std::uint32_t>(best) << 1 |
                       static_cast<std::uint32_t>(which));
      ++lit_freq[kLengths.symbol[best]];
      ++dist_freq[static_cast<std::size_t>(dist_code[static_cast<std::size_t>(which)])];
      i += best;
    } else {
      tokens.push_back(data[i]);
      ++lit_freq[data[i]];
      ++i;
    }
  }
  ++lit_freq[kEndOfBlock];

  std::vector<std::uint8_t> lit_len, dist_len;
  code_lengths(lit_freq, 15, lit_len);
  code_lengths(dist_freq, 15, dist_len);
  std::vector<std::uint32_t> lit_code, dist_codes;
  canonical_codes(lit_len, lit_code);
  canonical_codes(dist_len, dist_codes);

  // The code lengths of both alphabets, run-length coded with symbols 16, 17 and 18.
  int hlit = kLitLenCodes, hdist = kDistCodes;
  while (hlit > 257 && lit_len[static_cast<std::size_t>(hlit) - 1] == 0) --hlit;
  while (hdist > 1 && dist_len[static_cast<std::size_t>(hdist) - 1] == 0) --hdist;
  std::vector<std::uint8_t> all(lit_len.begin(), lit_len.begin() + hlit);
  all.insert(all.end(), dist_len.begin(), dist_len.begin() + hdist);
  std::vector<std::pair<int, int>> runs;  // symbol, extra bits value
  std::vector<std::uint32_t> cl_freq(kCodeLengthCodes, 0);
  for (std::size_t k = 0; k < all.size();) {
    const std::uint8_t len = all[k];
    std::size_t run = 1;
    while (k + run < all.size() && all[k + run] == len) ++run;
    std::size_t left = run;
    if (len == 0) {
      while (left >= 11) {
        const std::size_t r = std::min<std::size_t>(left, 138);
        runs.emplace_back(18, static_cast<int>(r - 11));
        left -= r;
      }
      if (left >= 3) {
        runs.emplace_back(17, static_cast<int>(left - 3));
        left = 0;
      }
    } else {
      runs.emplace_back(len, 0);
      --left;
      while (left >= 3) {
        const std::size_t r = std::min<std::size_t>(left, 6);
        runs.emplace_back(16, static_cast<int>(r - 3));
        left -= r;
      }
    }
    for (; left > 0; --left) runs.emplace_back(len, 0);
    k += run;
  }
  for (const auto& [symbol, extra] : runs) ++cl_freq[static_cast<std::size_t>(symbol)];
  std::vector<std::uint8_t> cl_len;
  code_lengths(cl_freq, 7, cl_len);
  std::vector<std::uint32_t> cl_code;
  canonical_codes(cl_len, cl_code);
  int hclen = kCodeLengthCodes;
  while (hclen > 4 &&
         cl_len[static_cast<std::size_t>(kCodeLengthOrder[static_cast<std::size_t>(hclen) - 1])] ==
             0)
    --hclen;

  // A literal takes at most 15 bits for its byte, a match at most 15 + 5 + 15 + 13 bits for at
  // least 3 bytes: under 2 bytes per input byte; the header takes under 700 bytes.
  const std::size_t start = out.size();
  out.resize(start + 2 * size + 1024);
  std::uint8_t* p = out.data() + start;
  *p++ = 0x78;  // zlib: deflate, 32 KB window
  *p++ = 0x01;  // fastest-level flag; 0x7801 is a multiple of 31
  BitWriter w(p);
  w.put(1, 1);  // the final block
  w.put(2, 2);  // dynamic Huffman codes
  w.put(static_cast<std::uint32_t>(hlit - 257), 5);
  w.put(static_cast<std::uint32_t>(hdist - 1), 5);
  w.put(static_cast<std::uint32_t>(hclen - 4), 4);
  for (int k = 0; k < hclen; ++k)
    w.put(cl_len[static_cast<std::size_t>(kCodeLengthOrder[static_cast<std::size_t>(k)])], 3);
  for (const auto& [symbol, extra] : runs) {
    w.put(cl_code[static_cast<std::size_t>(symbol)], cl_len[static_cast<std::size_t>(symbol)]);
    if (symbol == 16) w.put(static_cast<std::uint32_t>(extra), 2);
    if (symbol == 17) w.put(static_cast<std::uint32_t>(extra), 3);
    if (symbol == 18) w.put(static_cast<std::uint32_t>(extra), 7);
  }
  std::array<std::uint32_t, 2> dcode{}, dbits{}, dextra{}, dextra_bits{};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto c = static_cast<std::size_t>(dist_code[k]);
    dcode[k] = dist_codes[c];
    dbits[k] = dist_len[c];
    dextra[k] = static_cast<std::uint32_t>(distance[k]) - static_cast<std::uint32_t>(kDistBase[c]);
    dextra_bits[k] = static_cast<std::uint32_t>(kDistExtra[c]);
  }
  for (const std::uint32_t t : tokens) {
    if (!(t & kMatchFlag)) {
      w.put(lit_code[t], lit_len[t]);
      continue;
    }
    const std::size_t len = (t & ~kMatchFlag) >> 1, which = t & 1;
    const std::size_t sym = kLengths.symbol[len];
    w.put(lit_code[sym], lit_len[sym]);
    const int extra = kLengthExtra[sym - 257];
    if (extra > 0)
      w.put(static_cast<std::uint32_t>(len) - static_cast<std::uint32_t>(kLengthBase[sym - 257]),
            extra);
    w.put(dcode[which], static_cast<int>(dbits[which]));
    if (dextra_bits[which] > 0) w.put(dextra[which], static_cast<int>(dextra_bits[which]));
  }
  w.put(lit_code[kEndOfBlock], lit_len[kEndOfBlock]);
  p = w.finish();
  const std::uint32_t check = adler32(data, size);
  for (int shift = 24; shift >= 0; shift -= 8) *p++ = static_cast<std::uint8_t>(check >> shift);
  out.resize(static_cast<std::size_t>(p - out.data()));
}

}  // namespace e2e::data
