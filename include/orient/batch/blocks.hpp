// orient/batch/blocks.hpp: how the array-of-structures forms of the batch kernels run at the
// speed of the structure-of-arrays ones: in blocks of `aos_block` elements, copied into component
// arrays on the stack (a few KB, in L1), computed there by the structure-of-arrays loop, and
// copied out.
//
// Why: GCC and clang vectorise a loop over Quat<T> elements (four components) only when its body
// is simple, and one over Mat3<T> (nine) hardly at all; with a body of selects and square roots
// they keep it scalar, and a scalar branch-free kernel is slower than the branchy scalar function
// it replaces (measured, float: to_quat(Mat3) 25 ns per element against the scalar loop's 11,
// to_mat3 4.6 against 3.5). Copying to and from the blocks costs a few cycles per element (the
// compilers vectorise the copies of quaternions; those of matrices are written in SIMD registers,
// orient/batch/matrix_elements.hpp), so the kernels whose direct loop
// vectorises well (products, rotations of vectors) keep it. Results are those of the
// structure-of-arrays form, element by element.
// Only for float and double (the types the kernels vectorise); other scalar types keep their
// direct loops. In place (out = in exactly) stays correct: a block is read before it is written.
#pragma once

#include "../matrix.hpp"
#include "../quaternion.hpp"
#include "always_inline.hpp"
#include "loop.hpp"
#include "matrix_elements.hpp"

#include <algorithm>
#include <cstddef>
#include <type_traits>

namespace orient::batch::detail {

/// Whether the array-of-structures forms of T's kernels go through blocks.
template<class T>
inline constexpr bool blocked_aos = std::is_same_v<T, float> || std::is_same_v<T, double>;

/// Elements per block: 128 (a block of quaternions is 2 KB in float, 4 KB in double; the largest
/// set a kernel keeps, a matrix and a quaternion, 6.5 KB in double).
inline constexpr std::size_t aos_block = 128;

/// Calls f(first, count) for consecutive blocks of at most aos_block elements covering
/// [begin, end).
template<class F>
ORIENT_BATCH_ALWAYS_INLINE void for_each_block(std::size_t begin, std::size_t end, F&& f) {
    for (std::size_t b = begin; b < end; b += aos_block)
        f(b, std::min(aos_block, end - b));
}

/// A block of quaternions as four component arrays.
template<class T>
struct QuatBlock {
    alignas(64) T x[aos_block];
    alignas(64) T y[aos_block];
    alignas(64) T z[aos_block];
    alignas(64) T w[aos_block];

    /// Components of q[0, m) into the block (m ≤ aos_block).
    ORIENT_BATCH_ALWAYS_INLINE void load(const Quat<T>* q, std::size_t m) {
        for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
            x[e] = q[e].x, y[e] = q[e].y, z[e] = q[e].z, w[e] = q[e].w;
        });
    }
    /// The block's first m quaternions into q[0, m).
    ORIENT_BATCH_ALWAYS_INLINE void store(Quat<T>* q, std::size_t m) const {
        for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
            q[e] = Quat<T>::from_xyzw(x[e], y[e], z[e], w[e]);
        });
    }
};

/// A block of 3×3 matrices as nine element arrays, m[3r + c] holding element (r, c).
template<class T>
struct Mat3Block {
    alignas(64) T m[9][aos_block];

    /// Elements of a[0, count) into the block (count ≤ aos_block): whole groups in SIMD
    /// registers where the target has them (orient/batch/matrix_elements.hpp), the rest one by one.
    ORIENT_BATCH_ALWAYS_INLINE void load(const Mat3<T>* a, std::size_t count) {
        T* rows[9];
        for (std::size_t k = 0; k < 9; ++k)
            rows[k] = m[k];
        for (std::size_t e = load_matrix_elements<T>(a, count, rows); e < count; ++e)
            for (std::size_t k = 0; k < 9; ++k)
                m[k][e] = a[e].m[k / 3][k % 3];
    }
    /// The block's first count matrices into a[0, count).
    ORIENT_BATCH_ALWAYS_INLINE void store(Mat3<T>* a, std::size_t count) const {
        const T* rows[9];
        for (std::size_t k = 0; k < 9; ++k)
            rows[k] = m[k];
        for (std::size_t e = store_matrix_elements<T>(rows, count, a); e < count; ++e)
            for (std::size_t k = 0; k < 9; ++k)
                a[e].m[k / 3][k % 3] = m[k][e];
    }
};

} // namespace orient::batch::detail
