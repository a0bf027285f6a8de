#pragma once

// Hamming distances between binary descriptors (ORB/BRIEF: 32 bytes; any multiple of 32), one
// query against a list of train descriptors, by kernels chosen at run time: 64-bit popcount,
// AVX2 (nibble lookup), AVX-512BW (nibble lookup, two descriptors per register). Every kernel
// gives the same numbers. (AVX-512 VPOPCNTDQ is not used: no machine here has it to test on.)

#include <cstdint>
#include <vector>

namespace stereotrack {

enum class HammingKernel { kScalar, kAvx2, kAvx512 };

// Whether this CPU runs the kernel.
bool Supported(HammingKernel kernel);
// The fastest kernel this CPU runs.
HammingKernel BestHammingKernel();
const char* Name(HammingKernel kernel);
// The kernels this CPU runs, slowest first.
std::vector<HammingKernel> SupportedHammingKernels();

// out[k] = distance from `query` to the descriptor at train + index[k] * bytes, k < count.
// `bytes` must be a positive multiple of 32; the kernel must be supported.
void HammingDistances(HammingKernel kernel,
                      const uint8_t* query,
                      const uint8_t* train,
                      int bytes,
                      const int* index,
                      int count,
                      int* out);

}  // namespace stereotrack
