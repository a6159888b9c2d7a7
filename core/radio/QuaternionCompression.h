#pragma once

// Internal to core/radio. The public compressQuaternion / decompressQuaternion are declared in
// CrtpMessages.h; this adds the check the uplink decoder needs on received codes.

#include <cstdint>

namespace swarm::crtp::detail {

/// False for a compressed quaternion (cflib utils/encoding.py) whose three small components alone
/// exceed unit length: no unit quaternion gives such a code, and the firmware's sqrt(1 - sum) would
/// turn it into NaN.
bool encodesUnitQuaternion(std::uint32_t packed);

} // namespace swarm::crtp::detail
