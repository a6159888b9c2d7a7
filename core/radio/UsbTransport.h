#pragma once

// The USB transfers the Crazyradio driver needs, behind an interface so the driver's own logic
// (CrazyradioDongle, CrazyradioLink) runs unchanged against libusb (LibusbTransport) and against an
// emulated dongle in the tests (tests/radio/EmulatedCrazyradio.h). The transfers are the ones of
// crazyradio-firmware docs/functional-areas/usb_radio_protocol.md: vendor control requests on EP0,
// radio packets on EP1 OUT (0x01) and the ack reply on EP1 IN (0x81).

#include "radio/CrazyradioProtocol.h"
#include "util/Result.h"

#include <QString>

#include <chrono>
#include <cstdint>
#include <span>

namespace swarm::radio {

/// One opened and claimed Crazyradio (or an emulation of one). Not thread-safe: one radio thread
/// owns it. Every failure is an Error whose `where` names the device ("Crazyradio on bus 1
/// address 5") and the transfer, and whose `what` says what went wrong (libusb's error name).
class UsbTransport
{
public:
    virtual ~UsbTransport() = default;

    /// "Crazyradio on bus 1 address 5", for error messages and logs.
    virtual QString deviceName() const = 0;
    /// bcdDevice of the device descriptor: the firmware version (CrazyradioFirmware.h).
    virtual std::uint16_t deviceVersion() const = 0;

    /// A host-to-device control transfer: setup.requestType (0x40 for the vendor requests),
    /// request, value, index and setup.dataStage() as the OUT data stage.
    virtual Status controlOut(const UsbSetup &setup, std::chrono::milliseconds timeout) = 0;
    /// A device-to-host control transfer (requestType 0xC0): reads up to buffer.size() bytes and
    /// returns how many came. setup.length is ignored; the buffer size is the wLength sent.
    virtual Result<std::size_t> controlIn(const UsbSetup &setup, std::span<std::uint8_t> buffer,
                                          std::chrono::milliseconds timeout) = 0;
    /// Writes bytes to a bulk OUT endpoint; returns the number written.
    virtual Result<std::size_t> bulkOut(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                                        std::chrono::milliseconds timeout) = 0;
    /// Reads one bulk IN transfer of at most buffer.size() bytes; returns the number read.
    virtual Result<std::size_t> bulkIn(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                                       std::chrono::milliseconds timeout) = 0;
};

} // namespace swarm::radio
