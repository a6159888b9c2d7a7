#pragma once

#include "radio/CrazyradioProtocol.h"
#include "util/Result.h"

#include <QString>

#include <cstdint>

namespace swarm::radio {

/// A cflib radio URI, radio://<dongle index>/<channel>/<250K|1M|2M>/<address hex>
/// (cflib crtp/radiodriver.py parse_uri). Trailing parts may be left out and
/// take cflib's defaults: channel 2, 2M, address E7E7E7E7E7. The address is left-padded with zeros to
/// 10 hex digits. Dongle serials, the "*" wildcard and query options (?rate_limit=, ?safelink=) are
/// not supported and are reported as errors rather than ignored.
struct RadioUri
{
    static constexpr int kDefaultChannel = 2;

    int dongleIndex = 0;
    int channel = kDefaultChannel;
    DataRate rate = DataRate::Rate2M;
    RadioAddress address = kDefaultAddress;

    /// The full form, address in upper-case hex: radio://0/80/2M/E7E7E7E701.
    QString toString() const;

    /// Errors name the URI and the part that is wrong (scheme, index, channel, rate, address).
    static Result<RadioUri> parse(const QString &uri);

    /// The id a Crazyflie answers to in packed broadcasts (firmware locSrvInit: address & 0xFF).
    std::uint8_t lastAddressByte() const { return address.back(); }

    bool operator==(const RadioUri &) const = default;
};

} // namespace swarm::radio
