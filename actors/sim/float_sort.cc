#include "actors/sim/float_sort.h"

#include <cstdint>
#include <cstring>

namespace lsnav::actors::sim {
namespace {

constexpr int kDigitBits = 11;  // three passes cover 32 bits
constexpr uint32_t kBuckets = 1u << kDigitBits;
constexpr uint32_t kSign = 0x80000000u;

// A key whose unsigned order is the float's: a negative float's bits flipped (a larger
// magnitude, a smaller key), a positive float's with the sign bit set.
uint32_t Key(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return (bits & kSign) != 0 ? ~bits : bits | kSign;
}

float FromKey(uint32_t key) {
  const uint32_t bits = (key & kSign) != 0 ? key & ~kSign : ~key;
  float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

}  // namespace

void SortFloats(std::vector<float>* values) {
  std::vector<uint32_t> keys(values->size()), scratch(values->size());
  for (size_t i = 0; i < values->size(); ++i) keys[i] = Key((*values)[i]);
  for (int shift = 0; shift < 32; shift += kDigitBits) {
    std::vector<size_t> start(kBuckets + 1, 0);
    for (uint32_t k : keys) ++start[((k >> shift) & (kBuckets - 1)) + 1];
    for (uint32_t b = 0; b < kBuckets; ++b) start[b + 1] += start[b];
    for (uint32_t k : keys) scratch[start[(k >> shift) & (kBuckets - 1)]++] = k;  // stable: LSD's order holds
    keys.swap(scratch);
  }
  for (size_t i = 0; i < values->size(); ++i) (*values)[i] = FromKey(keys[i]);
}

}  // namespace lsnav::actors::sim
