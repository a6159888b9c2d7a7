#pragma once

// What a Crazyradio's firmware version (bcdDevice) tells the driver (cflib drivers/crazyradio.py reads
// it; the releases are in bitcraze/crazyradio-firmware's history): the Crazyradio PA reports 0.x for
// numbered releases (0.4 ... 0.53) and 99.xx for the later development builds (99.54 makes no-ack
// broadcast work, 99.55 sends two packets per transfer); Crazyradio 2.0 in its legacy-protocol build
// reports its app version (5.0 and later; before 5.0 Zephyr put its kernel version there).

#include <QString>

#include <cstdint>

namespace swarm::radio {

enum class CrazyradioModel { CrazyradioPA, Crazyradio2 };

struct CrazyradioFirmware
{
    std::uint16_t bcdDevice = 0;
    /// cflib's reading: the two bytes printed as hex digits, "major.minor" (0x0053 -> "0.53",
    /// 0x9955 -> "99.55", 0x0504 -> "5.4").
    QString text;
    /// The same as a number, as cflib compares it (0.53 > 0.4).
    double number = 0.0;
    /// Guessed from the number alone: 0.x and 99.x are PA builds, anything else Crazyradio 2.0.
    CrazyradioModel model = CrazyradioModel::CrazyradioPA;

    /// cflib refuses firmware below 0.3.
    bool usable() const { return number >= 0.3; }
    /// ARC, ARD, power, carrier and ack enable exist from 0.4 (cflib skips them below).
    bool configurable() const { return number >= 0.4; }
    /// No-ack broadcast works on PA 99.54+ and, as crazyflie-link-cpp checks, Crazyradio 2.0 3.2+.
    bool broadcasts() const;
    /// Crazyradio 2.0 does not transmit at 250 kbps (crazyradio2-firmware src/legacy_usb.c).
    bool supports250K() const { return model == CrazyradioModel::CrazyradioPA; }

    /// "0.53 (Crazyradio PA)", and what is missing when it is not everything the driver uses.
    QString describe() const;

    static CrazyradioFirmware fromBcdDevice(std::uint16_t bcdDevice);
};

} // namespace swarm::radio
