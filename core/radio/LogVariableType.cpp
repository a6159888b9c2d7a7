#include "radio/LogVariableType.h"

#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

namespace swarm::radio {

namespace {

std::uint32_t littleEndian(std::span<const std::uint8_t> bytes)
{
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i)
        v |= static_cast<std::uint32_t>(bytes[i]) << (8 * i);
    return v;
}

// IEEE 754 binary16: 1 sign, 5 exponent (bias 15), 10 mantissa bits (the firmware's fp16 log
// type, log.c uses the same layout).
double halfToDouble(std::uint16_t h)
{
    const double sign = (h & 0x8000u) ? -1.0 : 1.0;
    const int exponent = (h >> 10) & 0x1F;
    const int mantissa = h & 0x3FF;
    if (exponent == 0)
        return sign * std::ldexp(mantissa, -24); // subnormal: mantissa x 2^-14 x 2^-10
    if (exponent == 0x1F)
        return mantissa == 0 ? sign * std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
    return sign * std::ldexp(mantissa + 1024, exponent - 25);
}

} // namespace

std::size_t logTypeSize(std::uint8_t type)
{
    switch (type) {
    case 1:
    case 4:
        return 1;
    case 2:
    case 5:
    case 8:
        return 2;
    case 3:
    case 6:
    case 7:
        return 4;
    default:
        return 0;
    }
}

const char *logTypeName(std::uint8_t type)
{
    switch (type) {
    case 1: return "u8";
    case 2: return "u16";
    case 3: return "u32";
    case 4: return "i8";
    case 5: return "i16";
    case 6: return "i32";
    case 7: return "float";
    case 8: return "fp16";
    default: return "unknown";
    }
}

double readLogValue(std::uint8_t type, std::span<const std::uint8_t> bytes)
{
    assert(logTypeSize(type) != 0 && bytes.size() == logTypeSize(type));
    const std::uint32_t v = littleEndian(bytes);
    switch (type) {
    case 1:
    case 2:
    case 3:
        return v;
    case 4:
        return static_cast<std::int8_t>(v);
    case 5:
        return static_cast<std::int16_t>(v);
    case 6:
        return static_cast<std::int32_t>(v);
    case 7:
        return std::bit_cast<float>(v);
    case 8:
        return halfToDouble(static_cast<std::uint16_t>(v));
    default:
        return 0.0;
    }
}

} // namespace swarm::radio
