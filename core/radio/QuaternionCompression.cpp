// Compressed quaternion of cflib utils/encoding.py (firmware quatcompress.h): 2 bits for
// the index of the largest component, then 1 sign + 9 magnitude bits for each of the other three.

#include "radio/QuaternionCompression.h"

#include "radio/CrtpMessages.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace swarm::crtp {

namespace {

constexpr std::uint32_t kQuatMagnitudeMax = 511; // 9 bits
constexpr std::uint32_t kQuatSignBit = 1u << 9;
constexpr int kQuatComponentBits = 10;
// Non-largest components of a unit quaternion are at most 1/sqrt(2), so the magnitude is scaled
// by sqrt(2) to use the full 9 bits (cflib utils/encoding.py).
constexpr float kSqrt2 = std::numbers::sqrt2_v<float>;

std::size_t largestQuatIndex(std::uint32_t packed)
{
    return packed >> 30;
}

// Walks the three small components from the least significant group up, which is the reverse of
// the order compression shifts them in.
std::array<float, 4> smallQuatComponents(std::uint32_t packed)
{
    std::array<float, 4> q{};
    const std::size_t largest = largestQuatIndex(packed);
    for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t i = 3 - k;
        if (i == largest)
            continue;
        const float magnitude =
            static_cast<float>(packed & kQuatMagnitudeMax) / (static_cast<float>(kQuatMagnitudeMax) * kSqrt2);
        q[i] = (packed & kQuatSignBit) ? -magnitude : magnitude;
        packed >>= kQuatComponentBits;
    }
    return q;
}

float sumOfSquares(const std::array<float, 4> &q)
{
    float sum = 0.0f;
    for (float c : q)
        sum += c * c;
    return sum;
}

} // namespace

bool detail::encodesUnitQuaternion(std::uint32_t packed)
{
    return sumOfSquares(smallQuatComponents(packed)) <= 1.0f;
}

std::uint32_t compressQuaternion(const std::array<float, 4> &q)
{
    std::size_t largest = 0;
    for (std::size_t i = 1; i < 4; ++i) {
        if (std::fabs(q[i]) > std::fabs(q[largest]))
            largest = i;
    }
    // q and -q are the same rotation; signs are sent relative to the largest component, which the
    // receiver rebuilds as positive.
    const bool flip = q[largest] < 0.0f;
    std::uint32_t packed = static_cast<std::uint32_t>(largest);
    for (std::size_t i = 0; i < 4; ++i) {
        if (i == largest)
            continue;
        assert(std::isfinite(q[i]));
        const auto magnitude = std::min(kQuatMagnitudeMax, static_cast<std::uint32_t>(std::lround(
            static_cast<float>(kQuatMagnitudeMax) * std::fabs(q[i]) * kSqrt2)));
        // No sign on a zero magnitude, so q and -q (and -0.0) give one code.
        const bool negative = magnitude != 0 && (q[i] < 0.0f) != flip;
        packed = (packed << kQuatComponentBits) | (negative ? kQuatSignBit : 0u) | magnitude;
    }
    return packed;
}

std::array<float, 4> decompressQuaternion(std::uint32_t packed)
{
    std::array<float, 4> q = smallQuatComponents(packed);
    q[largestQuatIndex(packed)] = std::sqrt(std::max(0.0f, 1.0f - sumOfSquares(q)));
    return q;
}

} // namespace swarm::crtp
