#include "radio/CrazyradioProtocol.h"

#include <algorithm>
#include <cassert>

namespace swarm::radio {

namespace {

// Status byte of the IN reply (crazyradio-firmware usb_radio_protocol.md).
constexpr std::uint8_t kStatusAck = 0x01;
constexpr std::uint8_t kStatusPowerDetector = 0x02;
constexpr int kStatusRetriesShift = 4;

constexpr std::uint16_t kArdAckPayloadFlag = 0x80;
constexpr int kMaxArdAckPayload = 32;
constexpr std::chrono::microseconds kArdStep{250};
constexpr int kArdSteps = 16; // 0x00..0x0F = 250..4000 µs

UsbSetup vendorSetup(VendorRequest request, std::uint16_t value)
{
    UsbSetup setup;
    setup.request = static_cast<std::uint8_t>(request);
    setup.value = value;
    return setup;
}

Error setupError(const char *request, QString what)
{
    return makeError(QStringLiteral("Crazyradio %1").arg(QLatin1String(request)), std::move(what));
}

Error replyError(QString what)
{
    return makeError(QStringLiteral("Crazyradio IN reply"), std::move(what));
}

} // namespace

std::array<std::uint8_t, 8> UsbSetup::bytes() const
{
    const auto low = [](std::uint16_t v) { return static_cast<std::uint8_t>(v & 0xFF); };
    const auto high = [](std::uint16_t v) { return static_cast<std::uint8_t>(v >> 8); };
    return {requestType, request, low(value), high(value), low(index), high(index), low(length),
        high(length)};
}

Result<UsbSetup> UsbSetup::setChannel(int channel)
{
    if (channel < 0 || channel > kMaxChannel)
        return setupError("SET_RADIO_CHANNEL",
            QStringLiteral("channel %1 is out of range 0-%2").arg(channel).arg(kMaxChannel));
    return vendorSetup(VendorRequest::SetRadioChannel, static_cast<std::uint16_t>(channel));
}

UsbSetup UsbSetup::setDataRate(DataRate rate)
{
    return vendorSetup(VendorRequest::SetDataRate, static_cast<std::uint16_t>(rate));
}

UsbSetup UsbSetup::setAddress(const RadioAddress &address)
{
    // The data stage carries the address in URI order, most significant byte first; the PA firmware
    // writes it to TX_ADDR and RX_ADDR_P0 as given (crazyradio-firmware main.c, cflib
    // radiodriver.py).
    UsbSetup setup = vendorSetup(VendorRequest::SetRadioAddress, 0);
    setup.data = address;
    setup.length = static_cast<std::uint16_t>(address.size());
    return setup;
}

UsbSetup UsbSetup::setPower(RadioPower power)
{
    return vendorSetup(VendorRequest::SetRadioPower, static_cast<std::uint16_t>(power));
}

Result<UsbSetup> UsbSetup::setArdForAckPayload(int ackPayloadBytes)
{
    if (ackPayloadBytes < 0 || ackPayloadBytes > kMaxArdAckPayload)
        return setupError("SET_RADIO_ARD",
            QStringLiteral("ack payload size %1 is out of range 0-%2 bytes")
                .arg(ackPayloadBytes).arg(kMaxArdAckPayload));
    return vendorSetup(VendorRequest::SetRadioArd,
        static_cast<std::uint16_t>(kArdAckPayloadFlag | static_cast<std::uint16_t>(ackPayloadBytes)));
}

Result<UsbSetup> UsbSetup::setArdDelay(std::chrono::microseconds delay)
{
    const auto steps = delay / kArdStep;
    if (delay % kArdStep != std::chrono::microseconds::zero() || steps < 1 || steps > kArdSteps)
        return setupError("SET_RADIO_ARD",
            QStringLiteral("delay %1 us is not a multiple of 250 us in 250-4000 us")
                .arg(static_cast<qlonglong>(delay.count())));
    return vendorSetup(VendorRequest::SetRadioArd, static_cast<std::uint16_t>(steps - 1));
}

Result<UsbSetup> UsbSetup::setArc(int retries)
{
    if (retries < 0 || retries > kMaxArc)
        return setupError("SET_RADIO_ARC",
            QStringLiteral("retry count %1 is out of range 0-%2").arg(retries).arg(kMaxArc));
    return vendorSetup(VendorRequest::SetRadioArc, static_cast<std::uint16_t>(retries));
}

UsbSetup UsbSetup::setAckEnable(bool enabled)
{
    return vendorSetup(VendorRequest::AckEnable, enabled ? 1 : 0);
}

UsbSetup UsbSetup::setContinuousCarrier(bool enabled)
{
    return vendorSetup(VendorRequest::SetContCarrier, enabled ? 1 : 0);
}

Result<RadioAck> parseAckReply(std::span<const std::uint8_t> in)
{
    if (in.empty() || in.size() > kMaxAckReply)
        return replyError(QStringLiteral("has %1 bytes, expected 1..%2 (status byte plus at most %3)")
                              .arg(in.size()).arg(kMaxAckReply).arg(kMaxRadioPayload));
    // Bits 3..2 are reserved on the PA (Crazyradio 2.0 inline mode uses bit 2), so they are ignored.
    const std::uint8_t status = in[0];
    const auto payload = in.subspan(1);

    RadioAck ack;
    ack.acked = (status & kStatusAck) != 0;
    // The PA reports retries and the power detector only for an acked packet (RadioAck): in an
    // unacked status those bits count nothing, and the caller counts the configured ARC.
    if (ack.acked) {
        ack.powerDetector = (status & kStatusPowerDetector) != 0;
        ack.retries = static_cast<std::uint8_t>(status >> kStatusRetriesShift);
    }
    if (!ack.acked && !payload.empty())
        return replyError(QStringLiteral("status 0x%1 says no ack, yet a %2-byte payload follows")
                              .arg(status, 2, 16, QLatin1Char('0')).arg(payload.size()));
    if (payload.empty())
        return ack;
    // A Crazyflie only ever answers with CRTP packets, so a 32-byte radio payload is an error too.
    auto packet = crtp::Packet::fromBytes(payload);
    if (!packet)
        return replyError(QStringLiteral("ack payload %1").arg(packet.error().what));
    ack.payload = std::move(packet).value();
    ack.hasPayload = true;
    return ack;
}

AckReplyBytes buildAckReply(const RadioAck &ack)
{
    AckReplyBytes reply;
    reply.size = 1;
    if (!ack.acked)
        return reply; // PA firmware: a bare 0x00, retries and power detector unreported (main.c)
    assert(ack.retries <= kMaxArc);
    reply.data[0] = static_cast<std::uint8_t>((ack.retries << kStatusRetriesShift)
        | (ack.powerDetector ? kStatusPowerDetector : 0) | kStatusAck);
    if (ack.hasPayload) {
        const auto bytes = ack.payload.bytes();
        std::copy(bytes.begin(), bytes.end(), reply.data.begin() + 1);
        reply.size = static_cast<std::uint8_t>(1 + bytes.size());
    }
    return reply;
}

} // namespace swarm::radio
