#pragma once

// Log variable types as the log TOC and log data carry them (firmware src/modules/interface/log.h,
// cflib crazyflie/log.py): 1 u8, 2 u16, 3 u32, 4 i8, 5 i16, 6 i32, 7 float, 8 fp16,
// little-endian and packed in a LogData payload.

#include <cstddef>
#include <cstdint>
#include <span>

namespace swarm::radio {

/// Bytes one value of the log type takes on the wire; 0 for a type log.h does not define.
std::size_t logTypeSize(std::uint8_t type);

/// "float", "u8", ... for error texts; "unknown" for a type log.h does not define.
const char *logTypeName(std::uint8_t type);

/// Reads one little-endian value. bytes.size() must equal logTypeSize(type) (asserted: callers
/// check the LogData length against the block layout first).
double readLogValue(std::uint8_t type, std::span<const std::uint8_t> bytes);

} // namespace swarm::radio
