#pragma once

// The Crazyradio PA USB interface (bitcraze/crazyradio-firmware
// docs/functional-areas/usb_radio_protocol.md, firmware/src/main.c): vendor control requests on
// EP0 that configure the nRF24 radio, and the bulk IN reply that follows every radio packet sent on
// EP1 OUT. Pure byte layouts, no libusb: the driver and the simulated dongle both build on these.

#include "radio/CrtpPacket.h"
#include "util/Result.h"

#include <array>
#include <chrono>
#include <cstdint>
#include <span>

namespace swarm::radio {

inline constexpr std::uint16_t kCrazyradioVendorId = 0x1915;
inline constexpr std::uint16_t kCrazyradioProductId = 0x7777;
/// The Nordic USB bootloader the dongle enumerates as after LAUNCH_BOOTLOADER (VID 0x1915).
inline constexpr std::uint16_t kCrazyradioBootloaderProductId = 0x0101;
inline constexpr std::uint8_t kConfigurationValue = 1;
/// The one interface, claimed by the driver and by the scanner's probe (libusb takes an int).
inline constexpr int kInterfaceNumber = 0;
inline constexpr std::uint8_t kBulkOutEndpoint = 0x01;
inline constexpr std::uint8_t kBulkInEndpoint = 0x81;

/// An nRF24 radio payload holds at most 32 bytes; the IN reply adds one status byte.
inline constexpr std::size_t kMaxRadioPayload = 32;
inline constexpr std::size_t kMaxAckReply = kMaxRadioPayload + 1;

inline constexpr int kMaxChannel = 125; ///< 2400 + channel MHz
inline constexpr int kMaxArc = 15;

/// Radio address, most significant byte first, as written in a URI (…E701 -> E7 E7 E7 E7 01).
using RadioAddress = std::array<std::uint8_t, 5>;
inline constexpr RadioAddress kDefaultAddress{0xE7, 0xE7, 0xE7, 0xE7, 0xE7};
/// Every Crazyflie's nRF also listens, never acking, on this address (crazyflie2-nrf-firmware src/esb.c).
inline constexpr RadioAddress kBroadcastAddress{0xFF, 0xE7, 0xE7, 0xE7, 0xE7};

/// bRequest values of the vendor requests (crazyradio-firmware inc/usb.h).
enum class VendorRequest : std::uint8_t {
    SetRadioChannel = 0x01,
    SetRadioAddress = 0x02,
    SetDataRate = 0x03,
    SetRadioPower = 0x04,
    SetRadioArd = 0x05,
    SetRadioArc = 0x06,
    AckEnable = 0x10,
    SetContCarrier = 0x20,
    ScanChannels = 0x21,
    LaunchBootloader = 0xFF,
};

/// wValue of SET_DATA_RATE. Crazyradio 2.0 does not transmit at 250 kbps (crazyradio2-firmware
/// src/legacy_usb.c).
enum class DataRate : std::uint8_t {
    Rate250K = 0,
    Rate1M = 1,
    Rate2M = 2,
};

/// wValue of SET_RADIO_POWER: nRF24 chip output. On the PA the amplifier follows, so Plus0dBm is
/// roughly +20 dBm at the antenna (crazyradio2-firmware src/legacy_usb.c maps the four steps to
/// about +2/+8/+12/+20 dBm for the PA).
enum class RadioPower : std::uint8_t {
    Minus18dBm = 0,
    Minus12dBm = 1,
    Minus6dBm = 2,
    Plus0dBm = 3,
};

/// One USB control transfer: the 8-byte SETUP packet and, for SET_RADIO_ADDRESS, the OUT data
/// stage. Built only through the factories below, which validate their arguments.
struct UsbSetup
{
    static constexpr std::uint8_t kHostToDeviceVendor = 0x40;

    std::uint8_t requestType = kHostToDeviceVendor;
    std::uint8_t request = 0;
    std::uint16_t value = 0;
    std::uint16_t index = 0;
    std::uint16_t length = 0; ///< bytes in the data stage
    std::array<std::uint8_t, 5> data{};

    /// bmRequestType, bRequest, wValue, wIndex, wLength; the 16-bit fields little-endian.
    std::array<std::uint8_t, 8> bytes() const;
    /// The OUT data stage, 'length' bytes (empty for all requests but SET_RADIO_ADDRESS).
    std::span<const std::uint8_t> dataStage() const { return {data.data(), length}; }

    bool operator==(const UsbSetup &) const = default;

    /// Channel 0–125; anything else the firmware would silently ignore, so it is an error here.
    static Result<UsbSetup> setChannel(int channel);
    static UsbSetup setDataRate(DataRate rate);
    static UsbSetup setAddress(const RadioAddress &address);
    static UsbSetup setPower(RadioPower power);
    /// ARD sized for an ack payload of 0–32 bytes: 0x80 | bytes, the firmware recomputes the delay
    /// when the data rate changes. cflib uses 32 bytes (0xA0).
    static Result<UsbSetup> setArdForAckPayload(int ackPayloadBytes);
    /// ARD as a fixed delay, 250–4000 µs in 250 µs steps (wValue = delay / 250 µs - 1).
    static Result<UsbSetup> setArdDelay(std::chrono::microseconds delay);
    /// Retransmissions 0–15.
    static Result<UsbSetup> setArc(int retries);
    /// With acks off each packet goes out once and no IN reply follows (broadcast, firmware/src/main.c).
    static UsbSetup setAckEnable(bool enabled);
    static UsbSetup setContinuousCarrier(bool enabled);
};

/// The bulk IN reply after a radio packet (usb_radio_protocol.md). Status byte: bit 0 ack received,
/// bit 1 power detector (ack stronger than about -64 dBm), bits 7..4 retransmissions used.
struct RadioAck
{
    bool acked = false;
    /// Retransmissions the dongle reported. The PA only fills this in when acked; for an unacked
    /// packet it is 0 here and the caller should count the configured ARC (as cflib does).
    std::uint8_t retries = 0;
    bool powerDetector = false;
    bool hasPayload = false;
    crtp::Packet payload; ///< meaningful only when hasPayload

    bool operator==(const RadioAck &) const = default;
};

/// Parses an IN reply: 1–33 bytes. The payload must be a CRTP packet (1–31 bytes), which is all a
/// Crazyflie sends, and only an acked reply carries one. Errors name the byte count or status.
Result<RadioAck> parseAckReply(std::span<const std::uint8_t> in);

/// An IN reply in fixed storage, for USB emulation and the simulated dongle.
struct AckReplyBytes
{
    std::array<std::uint8_t, kMaxAckReply> data{};
    std::uint8_t size = 0;

    std::span<const std::uint8_t> bytes() const { return {data.data(), size}; }
};

/// The reply the PA firmware would send: a lone 0x00 when not acked (retries and power detector
/// are not reported then), otherwise the status byte followed by the payload. Asserts retries <= 15.
AckReplyBytes buildAckReply(const RadioAck &ack);

} // namespace swarm::radio
