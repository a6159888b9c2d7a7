#pragma once

// Finding Crazyradio dongles on the USB buses (VID/PID 1915:7777, crazyradio-firmware usb_radio_protocol.md;
// firmware version from bcdDevice as cflib drivers/crazyradio.py reads it).

#include "util/Result.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace swarm::radio {

/// One Crazyradio (1915:7777) or a dongle in its Nordic bootloader (1915:0101).
struct CrazyradioInfo
{
    int bus = 0;
    int address = 0;
    QString serial;     ///< the USB serial string; empty when the device could not be opened
    QString firmware;   ///< bcdDevice as cflib prints it: "0.53", "99.55", "5.4"
    bool bootloader = false;
    bool accessible = false; ///< opened and interface 0 claimed (then released) during the scan
    QString problem;    ///< why it is not usable, with what to do about it; empty when usable

    std::uint16_t bcdDevice = 0;
    /// "99.55 (Crazyradio PA)", plus what this firmware lacks that the driver uses (CrazyradioFirmware.h).
    QString firmwareDetails;
};

/// A scan, with a note when the machine has no USB bus to look at (containers, CI).
struct CrazyradioScan
{
    std::vector<CrazyradioInfo> radios;
    QString note; ///< e.g. "no USB bus visible (/dev/bus/usb is missing)"; empty normally
};

/// Lists the Crazyradios, in libusb's enumeration order; a radio's position among the
/// non-bootloader entries is the dongle index of radio://<index>/... URIs. No dongle is an empty
/// list, not an error; so is a machine without USB buses (the reason is logged on swarm.radio).
/// Fails only when libusb itself cannot start on a machine that has USB, or cannot list devices.
Result<std::vector<CrazyradioInfo>> scanCrazyradios();

/// The same, with the note.
Result<CrazyradioScan> scanCrazyradiosWithNote();

/// The udev rule file shipped with SwarmStation, relative to the source tree and as installed.
inline constexpr const char *kUdevRulesSource = "resources/udev/99-crazyradio.rules";
inline constexpr const char *kUdevRulesInstalled = "/usr/share/swarmstation/udev/99-crazyradio.rules";

} // namespace swarm::radio
