// fuzz/euler_sequence_fuzz.cpp: EulerSequence parsing (orient/euler.hpp) and the Euler
// conversions of the sequences it accepts.
//
// Input: up to 8 bytes of text (length from the data), then angles. Properties:
// - the constructor, try_parse and checked::sequence agree with an independent reading of the
//   rule (one to three letters of x/y/z, one case, no axis twice in a row): accepted text
//   round-trips through name(), refused text throws orient::invalid_input quoting the text;
// - with_other_frame is an involution that reverses the axes and flips the frame;
// - for an accepted sequence, any finite angles build a unit quaternion, and to_euler of it
//   gives angles in the documented ranges that rebuild it (three axes) or that it misses by
//   the reported projection_error (one or two axes).
#include "fuzz_support.hpp"

#include <orient/checked.hpp>

#include <optional>
#include <string>

namespace {

using namespace orient;

/// The rule of euler.hpp, written again from its comment: the letters and whether uppercase.
struct Reference {
    bool valid = false;
    int count = 0;
    int axes[3] = {0, 0, 0};
    bool upper = false;
};

Reference reference_parse(std::string_view text) {
    Reference r;
    if (text.empty() || text.size() > 3) return r;
    int uppers = 0, lowers = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == 'X' || c == 'Y' || c == 'Z')
            r.axes[i] = c - 'X', ++uppers;
        else if (c == 'x' || c == 'y' || c == 'z')
            r.axes[i] = c - 'x', ++lowers;
        else
            return r;
        if (i > 0 && r.axes[i] == r.axes[i - 1]) return r;
    }
    if (uppers > 0 && lowers > 0) return r;
    r.valid = true;
    r.count = static_cast<int>(text.size());
    r.upper = uppers > 0;
    return r;
}

template<class T>
void check_angles(const EulerSequence& s, FuzzedDataProvider& in) {
    const T a = fuzz::any_number<T>(in), b = fuzz::any_number<T>(in), c = fuzz::any_number<T>(in);
    const EulerAngles<T> angles(s, a, b, c);
    Quat<T> q;
    try {
        q = checked::to_quat(angles);
    } catch (const invalid_input& e) {
        fuzz::check_message(e);
        bool finite = true;
        for (int i = 0; i < s.size(); ++i)
            finite = finite && std::isfinite(angles[i]);
        ORIENT_FUZZ_CHECK(!finite, "checked::to_quat refused finite Euler angles");
        return;
    }
    ORIENT_FUZZ_CHECK(fuzz::is_unit_within(q, T(16)), "Euler angles gave a non-unit quaternion");
    ORIENT_FUZZ_CHECK(q.w >= T(0), "conversion output has w < 0");
    const EulerResult<T> r = to_euler(q, s);
    const T eps = std::numeric_limits<T>::epsilon();
    const T pi_ = pi<T>();
    for (int i = 0; i < 3; ++i)
        ORIENT_FUZZ_CHECK(std::isfinite(r.angles[i]), "to_euler: non-finite angle");
    if (s.size() == 3) {
        if (s.is_tait_bryan())
            ORIENT_FUZZ_CHECK(std::abs(r.angles[1]) <= half_pi<T>(), "Tait-Bryan middle range");
        else
            ORIENT_FUZZ_CHECK(r.angles[1] >= T(0) && r.angles[1] <= pi_, "proper Euler middle");
        for (int i : {0, 2})
            ORIENT_FUZZ_CHECK(r.angles[i] > -pi_ && r.angles[i] <= pi_, "outer angle range");
        if (r.gimbal_lock) ORIENT_FUZZ_CHECK(r.angles[2] == T(0), "gimbal lock: third angle not 0");
        ORIENT_FUZZ_CHECK(fuzz::rotation_distance(to_quat(r.angles), q) <= 64 * eps,
                          "to_euler angles do not rebuild the rotation");
    } else {
        ORIENT_FUZZ_CHECK(r.projection_error >= T(0) && r.projection_error <= pi_ * (1 + eps),
                          "projection_error range");
        const long double miss = fuzz::rotation_distance(to_quat(r.angles), q);
        ORIENT_FUZZ_CHECK(std::abs(miss - static_cast<long double>(r.projection_error)) <=
                              1e3L * static_cast<long double>(std::sqrt(eps)),
                          "projection_error is not the angle missed");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider in(data, size);
    const std::string text = in.ConsumeRandomLengthString(8);
    const Reference want = reference_parse(text);

    const std::optional<EulerSequence> parsed = EulerSequence::try_parse(text);
    ORIENT_FUZZ_CHECK(parsed.has_value() == want.valid, "try_parse disagrees with the rule");
    try {
        const EulerSequence s = checked::sequence(text);
        ORIENT_FUZZ_CHECK(want.valid, "constructor accepted invalid text");
        ORIENT_FUZZ_CHECK(parsed && *parsed == s, "constructor differs from try_parse");
    } catch (const invalid_input& e) {
        ORIENT_FUZZ_CHECK(!want.valid, "constructor refused valid text");
        // The text quoted, control bytes as \xNN (what() is a C string: a raw NUL would end it).
        std::string shown;
        for (const char ch : text) {
            const unsigned char c = static_cast<unsigned char>(ch);
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            shown += c < 0x20 || c == 0x7f ? std::string(hex) : std::string(1, ch);
        }
        ORIENT_FUZZ_CHECK(std::string_view(e.what()).find("\"" + shown + "\": expected") !=
                              std::string_view::npos,
                          "error message does not quote the text");
        return 0;
    }
    const EulerSequence s = *parsed;
    ORIENT_FUZZ_CHECK(s.name() == text, "name() does not round-trip");
    ORIENT_FUZZ_CHECK(s.size() == want.count, "size()");
    ORIENT_FUZZ_CHECK(s.is_intrinsic() == want.upper && s.is_extrinsic() == !want.upper, "frame");
    for (int i = 0; i < s.size(); ++i)
        ORIENT_FUZZ_CHECK(index(s.axis(i)) == want.axes[i], "axis");
    ORIENT_FUZZ_CHECK(s.is_tait_bryan() == (want.count == 3 && want.axes[0] != want.axes[2]),
                      "is_tait_bryan");
    ORIENT_FUZZ_CHECK(s.is_proper_euler() == (want.count == 3 && want.axes[0] == want.axes[2]),
                      "is_proper_euler");
    const EulerSequence o = s.with_other_frame();
    ORIENT_FUZZ_CHECK(o.with_other_frame() == s && o.is_intrinsic() != s.is_intrinsic(),
                      "with_other_frame is not an involution flipping the frame");
    for (int i = 0; i < s.size(); ++i)
        ORIENT_FUZZ_CHECK(o.axis(i) == s.axis(s.size() - 1 - i), "with_other_frame axes");

    switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0:
        check_angles<float>(s, in);
        break;
    case 1:
        check_angles<double>(s, in);
        break;
    default:
        check_angles<long double>(s, in);
        break;
    }
    return 0;
}
