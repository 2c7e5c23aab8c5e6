// orient/euler.hpp: EulerSequence (the 24 conventions, and one- and two-axis sequences),
// EulerAngles, and the result type of decompositions.
//
// Convention (docs/conventions.md):
// - A sequence is axis letters. Uppercase = intrinsic (about the rotating body axes), lowercase =
//   extrinsic (about the fixed axes), as scipy's `Rotation.from_euler`. Angles are listed in the
//   order of the letters, in radians.
// - Intrinsic "ABC"(a, b, c) is R = R_A(a) · R_B(b) · R_C(c).
//   Extrinsic "abc"(a, b, c) is R = R_c(c) · R_b(b) · R_a(a). So "XYZ"(a, b, c) == "zyx"(c, b, a).
// - 12 three-axis sequences: Tait–Bryan (XYZ XZY YXZ YZX ZXY ZYX) and proper Euler (XYX XZX YXY
//   YZY ZXZ ZYZ), each intrinsic or extrinsic. One- and two-axis sequences ("Y", "YX") build
//   rotations the same way; no two consecutive letters may be equal.
#pragma once

#include "error.hpp"
#include "scalar.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace orient {

/// A coordinate axis.
enum class Axis : std::uint8_t { X = 0, Y = 1, Z = 2 };

/// 0, 1, 2 for X, Y, Z.
constexpr int index(Axis a) {
    return static_cast<int>(a);
}

/// Whether a sequence turns about the rotating body axes or the fixed axes.
enum class EulerFrame : std::uint8_t {
    intrinsic, ///< about the body axes, each moved by the rotations before it (uppercase letters)
    extrinsic  ///< about the fixed world axes (lowercase letters)
};

/// An Euler axis sequence: one to three axes and a frame. A literal type: parse it at compile
/// time (`constexpr EulerSequence s{"ZYX"}` or `"ZYX"_seq`), or at run time from user text.
class EulerSequence {
public:
    /// Parses "ZYX" (intrinsic), "zyx" (extrinsic), "YX", "y"... Throws invalid_input naming the
    /// text (control bytes as \xNN) when it is empty, longer than three letters, mixes cases, has a
    /// letter other than x/y/z, or repeats an axis in consecutive places. In a constant expression,
    /// bad text is a compile error.
    constexpr explicit EulerSequence(std::string_view text) {
        const auto parsed = try_parse(text);
        if (!parsed) throw invalid_input(error_message(text));
        *this = *parsed;
    }

    /// Parses like the constructor; returns std::nullopt instead of throwing.
    static constexpr std::optional<EulerSequence> try_parse(std::string_view text) {
        if (text.empty() || text.size() > 3) return std::nullopt;
        EulerSequence s;
        s.count_ = static_cast<std::uint8_t>(text.size());
        bool upper = false, lower = false;
        for (std::size_t i = 0; i < text.size(); ++i) {
            const char ch = text[i];
            int a;
            if (ch >= 'X' && ch <= 'Z')
                a = ch - 'X', upper = true;
            else if (ch >= 'x' && ch <= 'z')
                a = ch - 'x', lower = true;
            else
                return std::nullopt;
            s.axes_[i] = static_cast<Axis>(a);
            if (i > 0 && s.axes_[i] == s.axes_[i - 1]) return std::nullopt;
        }
        if (upper && lower) return std::nullopt;
        s.frame_ = upper ? EulerFrame::intrinsic : EulerFrame::extrinsic;
        return s;
    }

    /// Builds a sequence from axes and frame. Throws invalid_input for an axis repeated in
    /// consecutive places.
    constexpr EulerSequence(Axis a, Axis b, Axis c, EulerFrame frame)
        : axes_{a, b, c}, count_(3), frame_(frame) {
        if (a == b || b == c) throw invalid_input("Euler sequence repeats an axis consecutively");
    }

    /// Number of axes, 1 to 3.
    constexpr int size() const { return count_; }
    /// Axis i (0 = first letter). Precondition: i < size().
    constexpr Axis axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }
    constexpr EulerFrame frame() const { return frame_; }
    constexpr bool is_intrinsic() const { return frame_ == EulerFrame::intrinsic; }
    constexpr bool is_extrinsic() const { return frame_ == EulerFrame::extrinsic; }
    /// Three distinct axes (XYZ, ZYX, ...): middle angle in [−π/2, π/2].
    constexpr bool is_tait_bryan() const { return count_ == 3 && axes_[0] != axes_[2]; }
    /// Three axes with first == last (ZXZ, ...): middle angle in [0, π].
    constexpr bool is_proper_euler() const { return count_ == 3 && axes_[0] == axes_[2]; }

    /// The same rotations written in the other frame: intrinsic "ABC" ⇄ extrinsic "cba"; the
    /// angles are then listed in reverse order.
    constexpr EulerSequence with_other_frame() const {
        EulerSequence s = *this;
        for (int i = 0; i < count_; ++i)
            s.axes_[i] = axes_[count_ - 1 - i];
        s.frame_ = is_intrinsic() ? EulerFrame::extrinsic : EulerFrame::intrinsic;
        return s;
    }

    /// The letters, uppercase for intrinsic: "ZYX", "zxz".
    std::string name() const {
        std::string s;
        for (int i = 0; i < count_; ++i)
            s += static_cast<char>((is_intrinsic() ? 'X' : 'x') + index(axes_[i]));
        return s;
    }

    friend constexpr bool operator==(const EulerSequence&, const EulerSequence&) = default;
    friend std::ostream& operator<<(std::ostream& os, const EulerSequence& s) {
        return os << s.name();
    }

private:
    constexpr EulerSequence() = default;
    static std::string error_message(std::string_view text) {
        // Control bytes shown as \xNN: a NUL would otherwise end what() in the middle.
        std::string shown;
        for (const char ch : text) {
            const unsigned char c = static_cast<unsigned char>(ch);
            if (c < 0x20 || c == 0x7f) {
                shown += "\\x";
                shown += "0123456789abcdef"[c >> 4];
                shown += "0123456789abcdef"[c & 15];
            } else {
                shown += ch;
            }
        }
        return "unknown Euler sequence \"" + shown +
               "\": expected one to three of the letters X, Y, Z, all uppercase (intrinsic) "
               "or all lowercase (extrinsic), no axis twice in a row, such as \"ZYX\" or \"zxz\"";
    }

    std::array<Axis, 3> axes_{Axis::X, Axis::Y, Axis::Z};
    std::uint8_t count_{3};
    EulerFrame frame_{EulerFrame::intrinsic};
};

/// The 24 three-axis conventions as compile-time constants: `seq::ZYX` (intrinsic), `seq::zyx`
/// (extrinsic).
namespace seq {
#define ORIENT_SEQ(name) inline constexpr EulerSequence name{#name};
ORIENT_SEQ(XYZ)
ORIENT_SEQ(XZY)
ORIENT_SEQ(YXZ)
ORIENT_SEQ(YZX)
ORIENT_SEQ(ZXY)
ORIENT_SEQ(ZYX)
ORIENT_SEQ(XYX)
ORIENT_SEQ(XZX)
ORIENT_SEQ(YXY)
ORIENT_SEQ(YZY)
ORIENT_SEQ(ZXZ)
ORIENT_SEQ(ZYZ)
ORIENT_SEQ(xyz)
ORIENT_SEQ(xzy)
ORIENT_SEQ(yxz)
ORIENT_SEQ(yzx)
ORIENT_SEQ(zxy)
ORIENT_SEQ(zyx)
ORIENT_SEQ(xyx)
ORIENT_SEQ(xzx)
ORIENT_SEQ(yxy)
ORIENT_SEQ(yzy)
ORIENT_SEQ(zxz)
ORIENT_SEQ(zyz)
#undef ORIENT_SEQ
/// All 24 three-axis conventions, intrinsic first.
inline constexpr std::array<EulerSequence, 24> all = {XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX,
                                                      YXY, YZY, ZXZ, ZYZ, xyz, xzy, yxz, yzx,
                                                      zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz};
} // namespace seq

namespace literals {
/// `"ZYX"_seq`: an EulerSequence; bad text is a compile error in a constant expression.
consteval EulerSequence operator""_seq(const char* text, std::size_t n) {
    return EulerSequence{std::string_view(text, n)};
}
} // namespace literals

/// Angles for a sequence, in the order of its letters, in radians. Unused trailing entries of
/// one- and two-axis sequences are 0.
template<Scalar T>
struct EulerAngles {
    EulerSequence sequence{seq::XYZ};
    std::array<T, 3> angles{T(0), T(0), T(0)};

    EulerAngles() = default;
    EulerAngles(EulerSequence s, T a, T b = T(0), T c = T(0)) : sequence(s), angles{a, b, c} {}
    EulerAngles(EulerSequence s, const std::array<T, 3>& a) : sequence(s), angles(a) {}

    /// Angle i, in the order of the letters. Precondition: i < 3.
    T& operator[](int i) { return angles[static_cast<std::size_t>(i)]; }
    const T& operator[](int i) const { return angles[static_cast<std::size_t>(i)]; }

    friend bool operator==(const EulerAngles&, const EulerAngles&) = default;
    friend std::ostream& operator<<(std::ostream& os, const EulerAngles& e) {
        os << e.sequence << '(';
        for (int i = 0; i < e.sequence.size(); ++i)
            os << (i ? ", " : "") << e[i];
        return os << ')';
    }
};

/// What a decomposition into Euler angles returns.
template<Scalar T>
struct EulerResult {
    /// The angles. Three-axis sequences: Tait–Bryan middle angle in [−π/2, π/2], proper Euler
    /// middle angle in [0, π], the others in (−π, π] (the `nearest` variant leaves these ranges
    /// to stay near its reference triple).
    EulerAngles<T> angles;
    /// Gimbal lock: the middle angle is within the lock tolerance of a limit, only the sum or
    /// difference of the outer angles is determined, the third angle is set to 0 and the whole
    /// turn is in the first. The angles still rebuild the input rotation.
    bool gimbal_lock{false};
    /// For one- and two-axis sequences, which cannot hold every rotation: the angle (radians)
    /// between the input rotation and the one the angles build. 0 for three-axis sequences.
    T projection_error{0};
};

} // namespace orient
