// bench/speed_representation_float.cpp: axis/angle and Euler conversions in float
// (bench/speed_ops.hpp).
#include "speed_ops.hpp"

namespace orient::bench {
void register_representation_float() {
    // 256 elements (float: at most 13 KB of arrays, in L1): the batch kernels' compute limit;
    // 64 too, so that scripts/bench_table.py can take the time per element from 64 to 256
    // without a call's fixed cost (the latency of its last vector iteration).
    for (const std::size_t n :
         {std::size_t(64), std::size_t(256), std::size_t(65536), std::size_t(4000000)}) {
        representation_ops<float>(n);
    }
}
} // namespace orient::bench
