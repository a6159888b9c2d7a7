#pragma once

#include "radio/CrazyradioFirmware.h"
#include "radio/CrazyradioProtocol.h"
#include "radio/UsbTransport.h"

#include <chrono>
#include <memory>
#include <optional>

namespace swarm::radio {

/// Radio settings of a dongle (bitcraze/crazyradio-firmware
/// docs/functional-areas/usb_radio_protocol.md). The defaults are cflib's
/// dongle init: channel 2, 2M, E7E7E7E7E7, 0 dBm, ARC 3, ARD sized for a 32-byte ack, acks on.
struct DongleSettings
{
    int channel = 2;
    DataRate rate = DataRate::Rate2M;
    RadioAddress address = kDefaultAddress;
    RadioPower power = RadioPower::Plus0dBm;
    int arc = 3;
    int ardAckPayloadBytes = 32; ///< ARD = 0x80 | bytes: the firmware sizes the delay (0xA0 default)
    bool ackEnabled = true;

    bool operator==(const DongleSettings &) const = default;
};

/// Transfer timeouts. crazyflie_cpp uses 100 ms for writes and 10 ms for the IN read (src/Crazyradio.cpp);
/// the read gets 20 ms here because the ground station shares its cores with the solver.
struct DongleTimeouts
{
    std::chrono::milliseconds control{100};
    std::chrono::milliseconds bulkOut{100};
    std::chrono::milliseconds bulkIn{20};
};

/// One Crazyradio: configures its nRF24 through the vendor requests and exchanges radio packets
/// (crazyradio-firmware usb_radio_protocol.md, firmware/src/main.c). Remembers what it last set so that
/// switching between drones only sends the requests that change something (usually just
/// SET_RADIO_ADDRESS): each control transfer costs at least one 1 ms USB frame
/// (bitcraze.io/2016/08/crazyswarm). Not thread-safe; one radio thread owns it.
class CrazyradioDongle
{
public:
    explicit CrazyradioDongle(std::unique_ptr<UsbTransport> transport, DongleTimeouts timeouts = {});

    QString name() const { return m_transport->deviceName(); }
    const CrazyradioFirmware &firmware() const { return m_firmware; }

    /// Validates every field first (nothing is sent when one is out of range), then sends all of
    /// them in cflib's order: data rate, channel, carrier off, address, power, ARC, ARD, ack.
    /// Errors name the dongle, the field and the accepted range.
    Status configure(const DongleSettings &settings);

    // Each sends its request only when the value differs from what the dongle was last told.
    Status setChannel(int channel);
    Status setDataRate(DataRate rate);
    Status setAddress(const RadioAddress &address);
    Status setArc(int retries);
    Status setAckEnabled(bool enabled);

    /// One unicast exchange (crazyradio-firmware usb_radio_protocol.md): bulk OUT of the 1–32-byte
    /// payload, then the IN reply decoded. Acks must be on. When the Crazyflie did not ack, retries
    /// is the configured ARC (the PA does not report it; cflib does the same).
    Result<RadioAck> sendPacket(std::span<const std::uint8_t> payload);
    /// setAddress, then sendPacket.
    Result<RadioAck> sendPacketTo(const RadioAddress &address, std::span<const std::uint8_t> payload);
    /// Sends once without ack; no IN transfer follows (crazyradio-firmware main.c). Acks must be off.
    Status sendNoAck(std::span<const std::uint8_t> payload);
    /// Broadcast mode as crazyflie_cpp's broadcaster does it: broadcast address FFE7E7E7E7, ARC 0,
    /// acks off, then sendNoAck. The next sendPacketTo switches acks and ARC back on. Refused when
    /// the firmware cannot broadcast (PA below 99.54, CrazyradioFirmware.h).
    Status broadcast(std::span<const std::uint8_t> payload);

    /// The settings as last configured (unicast ones; broadcast switches are temporary).
    const DongleSettings &settings() const { return m_settings; }
    std::uint64_t controlTransfers() const { return m_controlTransfers; }

private:
    struct Known
    {
        std::optional<int> channel;
        std::optional<DataRate> rate;
        std::optional<RadioAddress> address;
        std::optional<int> arc;
        std::optional<bool> ack;
    };

    Status validate(const DongleSettings &settings) const;
    Status control(const UsbSetup &setup);
    Error fieldError(const Error &protocolError) const;
    Error error(QString what) const;

    std::unique_ptr<UsbTransport> m_transport;
    DongleTimeouts m_timeouts;
    CrazyradioFirmware m_firmware;
    DongleSettings m_settings;
    Known m_known;
    std::uint64_t m_controlTransfers = 0;
};

} // namespace swarm::radio
