#pragma once

#include <cstdint>

namespace swarm::sim {

// errno values the Crazyflie firmware puts in its param and log replies (param_logic.c, log.c);
// the simulated drone answers with the same numbers.
inline constexpr std::uint8_t kNotFound = 2;      // ENOENT
inline constexpr std::uint8_t kTooBig = 7;        // E2BIG
inline constexpr std::uint8_t kNoMemory = 12;     // ENOMEM
inline constexpr std::uint8_t kAccessDenied = 13; // EACCES
inline constexpr std::uint8_t kExists = 17;       // EEXIST
inline constexpr std::uint8_t kInvalid = 22;      // EINVAL

} // namespace swarm::sim
