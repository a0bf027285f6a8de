#include "stereotrack/detect/hamming_distance.h"

// GCC 12's AVX-512 insert intrinsics start from an undefined register, which its own
// -Wmaybe-uninitialized then reports inside the header; the upper half is always written.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop

#include <cstring>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

__attribute__((target("popcnt"))) void DistancesScalar(
    const uint8_t* query, const uint8_t* train, int bytes, const int* index, int count, int* out) {
  const int words = bytes / 8;
  uint64_t q[32];  // up to 256 bytes
  std::memcpy(q, query, bytes);
  for (int k = 0; k < count; ++k) {
    const uint8_t* t = train + static_cast<size_t>(index[k]) * bytes;
    int distance = 0;
    for (int w = 0; w < words; ++w) {
      uint64_t word;
      std::memcpy(&word, t + 8 * w, 8);
      distance += __builtin_popcountll(q[w] ^ word);
    }
    out[k] = distance;
  }
}

// Bits set in each byte of v, by the nibble lookup (Mula's method), summed per 64-bit lane.
__attribute__((target("avx2"))) inline __m256i PopcountLanes256(__m256i v) {
  const __m256i lut = _mm256_setr_epi8(0,
                                       1,
                                       1,
                                       2,
                                       1,
                                       2,
                                       2,
                                       3,
                                       1,
                                       2,
                                       2,
                                       3,
                                       2,
                                       3,
                                       3,
                                       4,
                                       0,
                                       1,
                                       1,
                                       2,
                                       1,
                                       2,
                                       2,
                                       3,
                                       1,
                                       2,
                                       2,
                                       3,
                                       2,
                                       3,
                                       3,
                                       4);
  const __m256i low = _mm256_set1_epi8(0x0f);
  const __m256i counts =
      _mm256_add_epi8(_mm256_shuffle_epi8(lut, _mm256_and_si256(v, low)),
                      _mm256_shuffle_epi8(lut, _mm256_and_si256(_mm256_srli_epi16(v, 4), low)));
  return _mm256_sad_epu8(counts, _mm256_setzero_si256());
}

__attribute__((target("avx2"))) inline int SumLanes256(__m256i lanes) {
  const __m128i s =
      _mm_add_epi64(_mm256_castsi256_si128(lanes), _mm256_extracti128_si256(lanes, 1));
  return static_cast<int>(_mm_cvtsi128_si64(s) + _mm_extract_epi64(s, 1));
}

__attribute__((target("avx2"))) void DistancesAvx2(
    const uint8_t* query, const uint8_t* train, int bytes, const int* index, int count, int* out) {
  const int blocks = bytes / 32;
  for (int k = 0; k < count; ++k) {
    const uint8_t* t = train + static_cast<size_t>(index[k]) * bytes;
    __m256i lanes = _mm256_setzero_si256();
    for (int b = 0; b < blocks; ++b) {
      const __m256i x =
          _mm256_xor_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(query + 32 * b)),
                           _mm256_loadu_si256(reinterpret_cast<const __m256i*>(t + 32 * b)));
      lanes = _mm256_add_epi64(lanes, PopcountLanes256(x));
    }
    out[k] = SumLanes256(lanes);
  }
}

// Two 32-byte blocks per register: the low half from train descriptor a, the high from b.
__attribute__((target("avx512f,avx512bw"))) inline __m512i PopcountLanes512Bw(__m512i v) {
  // Bits in 0..15, repeated in each 128-bit lane (lowest byte first).
  const __m512i lut = _mm512_set4_epi32(0x04030302, 0x03020201, 0x03020201, 0x02010100);
  const __m512i low = _mm512_set1_epi8(0x0f);
  const __m512i counts =
      _mm512_add_epi8(_mm512_shuffle_epi8(lut, _mm512_and_si512(v, low)),
                      _mm512_shuffle_epi8(lut, _mm512_and_si512(_mm512_srli_epi16(v, 4), low)));
  return _mm512_sad_epu8(counts, _mm512_setzero_si512());
}

__attribute__((target("avx512f,avx512bw"))) void DistancesAvx512(
    const uint8_t* query, const uint8_t* train, int bytes, const int* index, int count, int* out) {
  const int blocks = bytes / 32;
  int k = 0;
  for (; k + 2 <= count; k += 2) {
    const uint8_t* a = train + static_cast<size_t>(index[k]) * bytes;
    const uint8_t* b = train + static_cast<size_t>(index[k + 1]) * bytes;
    __m512i lanes = _mm512_setzero_si512();
    for (int blk = 0; blk < blocks; ++blk) {
      const __m256i q = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(query + 32 * blk));
      const __m512i qq = _mm512_inserti64x4(_mm512_zextsi256_si512(q), q, 1);
      const __m512i tt = _mm512_inserti64x4(
          _mm512_zextsi256_si512(
              _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + 32 * blk))),
          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + 32 * blk)),
          1);
      lanes = _mm512_add_epi64(lanes, PopcountLanes512Bw(_mm512_xor_si512(qq, tt)));
    }
    // Lanes 0..3 belong to a, 4..7 to b.
    alignas(64) int64_t sums[8];
    _mm512_store_si512(sums, lanes);
    out[k] = static_cast<int>(sums[0] + sums[1] + sums[2] + sums[3]);
    out[k + 1] = static_cast<int>(sums[4] + sums[5] + sums[6] + sums[7]);
  }
  if (k < count) DistancesScalar(query, train, bytes, index + k, count - k, out + k);
}

}  // namespace

bool Supported(HammingKernel kernel) {
  switch (kernel) {
    case HammingKernel::kScalar:
      return __builtin_cpu_supports("popcnt");
    case HammingKernel::kAvx2:
      return __builtin_cpu_supports("avx2");
    case HammingKernel::kAvx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
  }
  return false;
}

std::vector<HammingKernel> SupportedHammingKernels() {
  std::vector<HammingKernel> kernels;
  for (HammingKernel k : {HammingKernel::kScalar, HammingKernel::kAvx2, HammingKernel::kAvx512}) {
    if (Supported(k)) kernels.push_back(k);
  }
  return kernels;
}

HammingKernel BestHammingKernel() {
  const std::vector<HammingKernel> kernels = SupportedHammingKernels();
  CHECK(!kernels.empty(), "this CPU has no popcount instruction");
  return kernels.back();
}

const char* Name(HammingKernel kernel) {
  switch (kernel) {
    case HammingKernel::kScalar:
      return "popcnt64";
    case HammingKernel::kAvx2:
      return "avx2";
    case HammingKernel::kAvx512:
      return "avx512bw";
  }
  return "?";
}

void HammingDistances(HammingKernel kernel,
                      const uint8_t* query,
                      const uint8_t* train,
                      int bytes,
                      const int* index,
                      int count,
                      int* out) {
  CHECK(bytes > 0 && bytes % 32 == 0 && bytes <= 256,
        "descriptors of {} bytes (expected a multiple of 32, up to 256)",
        bytes);
  CHECK(Supported(kernel), "the {} Hamming kernel does not run on this CPU", Name(kernel));
  switch (kernel) {
    case HammingKernel::kScalar:
      return DistancesScalar(query, train, bytes, index, count, out);
    case HammingKernel::kAvx2:
      return DistancesAvx2(query, train, bytes, index, count, out);
    case HammingKernel::kAvx512:
      return DistancesAvx512(query, train, bytes, index, count, out);
  }
}

}  // namespace stereotrack
