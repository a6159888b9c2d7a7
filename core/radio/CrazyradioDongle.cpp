#include "radio/CrazyradioDongle.h"

#include "radio/RadioLogging.h"

#include <array>

namespace swarm::radio {

namespace {

// A reply is at most 33 bytes (crazyradio-firmware main.c: 1 status + 32); cflib reads 64, the
// endpoint's max packet, so that a longer answer shows up as an error instead of an overflow.
constexpr std::size_t kInBufferSize = 64;
// The firmware's power-on ARC (crazyradio-firmware usb_radio_protocol.md), which stays in force below 0.4.
constexpr int kFirmwareDefaultArc = 3;

} // namespace

CrazyradioDongle::CrazyradioDongle(std::unique_ptr<UsbTransport> transport, DongleTimeouts timeouts)
    : m_transport(std::move(transport)), m_timeouts(timeouts),
      m_firmware(CrazyradioFirmware::fromBcdDevice(m_transport->deviceVersion()))
{
}

Error CrazyradioDongle::error(QString what) const
{
    return makeError(name(), std::move(what));
}

Error CrazyradioDongle::fieldError(const Error &protocolError) const
{
    // CrazyradioProtocol says "Crazyradio SET_RADIO_ARC" / "retry count 16 is out of range 0-15";
    // the driver's message names the device, the field's range and then the request.
    return error(QStringLiteral("%1 (%2)").arg(protocolError.what, protocolError.where));
}

Status CrazyradioDongle::validate(const DongleSettings &s) const
{
    if (auto channel = UsbSetup::setChannel(s.channel); !channel)
        return fieldError(channel.error());
    const auto rate = static_cast<int>(s.rate);
    if (rate > static_cast<int>(DataRate::Rate2M))
        return error(QStringLiteral("data rate %1 is not 0 (250K), 1 (1M) or 2 (2M) (SET_DATA_RATE)").arg(rate));
    if (s.rate == DataRate::Rate250K && !m_firmware.supports250K())
        return error(QStringLiteral("data rate 250K: %1 does not transmit at 250 kbps; use 1M or 2M (SET_DATA_RATE)")
                         .arg(m_firmware.describe()));
    const auto power = static_cast<int>(s.power);
    if (power > static_cast<int>(RadioPower::Plus0dBm))
        return error(QStringLiteral("power %1 is not 0-3 (-18, -12, -6, 0 dBm) (SET_RADIO_POWER)").arg(power));
    if (auto arc = UsbSetup::setArc(s.arc); !arc)
        return fieldError(arc.error());
    if (auto ard = UsbSetup::setArdForAckPayload(s.ardAckPayloadBytes); !ard)
        return fieldError(ard.error());
    return Done{};
}

Status CrazyradioDongle::control(const UsbSetup &setup)
{
    ++m_controlTransfers;
    return m_transport->controlOut(setup, m_timeouts.control);
}

Status CrazyradioDongle::configure(const DongleSettings &settings)
{
    if (auto valid = validate(settings); !valid)
        return valid;
    if (!m_firmware.usable())
        return error(QStringLiteral("firmware %1 is too old (below 0.3); flash a newer one").arg(m_firmware.text));
    m_known = {};
    m_settings = settings;
    if (auto s = setDataRate(settings.rate); !s)
        return s;
    if (auto s = setChannel(settings.channel); !s)
        return s;
    if (m_firmware.configurable()) {
        if (auto s = control(UsbSetup::setContinuousCarrier(false)); !s)
            return s;
    }
    if (auto s = setAddress(settings.address); !s)
        return s;
    if (!m_firmware.configurable()) {
        // cflib skips power, ARC, ARD and ack enable below 0.4: the dongle keeps its defaults
        // (ARC 3, acks on, usb_radio_protocol.md), which is what the exchanges then assume.
        m_known.arc = kFirmwareDefaultArc;
        m_known.ack = true;
        m_settings.arc = kFirmwareDefaultArc;
        m_settings.ackEnabled = true;
        qCWarning(lcRadio) << name() << "firmware" << m_firmware.text << "predates 0.4: power, ARC, ARD and ack stay at their defaults";
        return Done{};
    }
    if (auto s = control(UsbSetup::setPower(settings.power)); !s)
        return s;
    if (auto s = setArc(settings.arc); !s)
        return s;
    if (auto s = control(UsbSetup::setArdForAckPayload(settings.ardAckPayloadBytes).value()); !s)
        return s;
    return setAckEnabled(settings.ackEnabled);
}

Status CrazyradioDongle::setChannel(int channel)
{
    if (m_known.channel == channel)
        return Done{};
    auto setup = UsbSetup::setChannel(channel);
    if (!setup)
        return fieldError(setup.error());
    m_known.channel.reset();
    if (auto s = control(setup.value()); !s)
        return s;
    m_known.channel = channel;
    m_settings.channel = channel;
    return Done{};
}

Status CrazyradioDongle::setDataRate(DataRate rate)
{
    if (m_known.rate == rate)
        return Done{};
    DongleSettings check = m_settings;
    check.rate = rate;
    if (auto valid = validate(check); !valid)
        return valid;
    m_known.rate.reset();
    if (auto s = control(UsbSetup::setDataRate(rate)); !s)
        return s;
    m_known.rate = rate;
    m_settings.rate = rate;
    return Done{};
}

Status CrazyradioDongle::setAddress(const RadioAddress &address)
{
    if (m_known.address == address)
        return Done{};
    m_known.address.reset();
    if (auto s = control(UsbSetup::setAddress(address)); !s)
        return s;
    m_known.address = address;
    if (address != kBroadcastAddress)
        m_settings.address = address;
    return Done{};
}

Status CrazyradioDongle::setArc(int retries)
{
    if (m_known.arc == retries)
        return Done{};
    auto setup = UsbSetup::setArc(retries);
    if (!setup)
        return fieldError(setup.error());
    m_known.arc.reset();
    if (auto s = control(setup.value()); !s)
        return s;
    m_known.arc = retries;
    return Done{};
}

Status CrazyradioDongle::setAckEnabled(bool enabled)
{
    if (m_known.ack == enabled)
        return Done{};
    m_known.ack.reset();
    if (auto s = control(UsbSetup::setAckEnable(enabled)); !s)
        return s;
    m_known.ack = enabled;
    return Done{};
}

Result<RadioAck> CrazyradioDongle::sendPacket(std::span<const std::uint8_t> payload)
{
    if (payload.empty() || payload.size() > kMaxRadioPayload)
        return error(QStringLiteral("radio payload of %1 bytes, expected 1-%2").arg(payload.size()).arg(kMaxRadioPayload));
    if (m_known.ack != true)
        return error(QStringLiteral("acks are off (broadcast mode), so no ack reply would come; switch them on first"));
    auto written = m_transport->bulkOut(kBulkOutEndpoint, payload, m_timeouts.bulkOut);
    if (!written)
        return written.error();
    if (written.value() != payload.size())
        return error(QStringLiteral("bulk OUT wrote %1 of %2 bytes").arg(written.value()).arg(payload.size()));

    std::array<std::uint8_t, kInBufferSize> in{};
    auto read = m_transport->bulkIn(kBulkInEndpoint, in, m_timeouts.bulkIn);
    if (!read)
        return read.error();
    auto ack = parseAckReply(std::span<const std::uint8_t>(in.data(), read.value()));
    if (!ack)
        return error(ack.error().toString());
    // The PA reports a bare 0x00 without ack: every retransmission was spent (crazyradio-firmware
    // main.c, cflib drivers/crazyradio.py).
    if (!ack.value().acked && m_known.arc)
        ack.value().retries = static_cast<std::uint8_t>(*m_known.arc);
    return ack;
}

Result<RadioAck> CrazyradioDongle::sendPacketTo(const RadioAddress &address, std::span<const std::uint8_t> payload)
{
    if (auto s = setAddress(address); !s)
        return s.error();
    if (auto s = setArc(m_settings.arc); !s)
        return s.error();
    if (auto s = setAckEnabled(true); !s)
        return s.error();
    return sendPacket(payload);
}

Status CrazyradioDongle::sendNoAck(std::span<const std::uint8_t> payload)
{
    // A longer transfer would be split into two radio packets by 99.55+ firmware
    // (crazyradio-firmware main.c); the driver does not use that yet, so it is refused rather than
    // silently split.
    if (payload.empty() || payload.size() > kMaxRadioPayload)
        return error(QStringLiteral("radio payload of %1 bytes, expected 1-%2").arg(payload.size()).arg(kMaxRadioPayload));
    if (m_known.ack != false)
        return error(QStringLiteral("acks are on, so the dongle would wait for one; switch them off first"));
    auto written = m_transport->bulkOut(kBulkOutEndpoint, payload, m_timeouts.bulkOut);
    if (!written)
        return written.error();
    if (written.value() != payload.size())
        return error(QStringLiteral("bulk OUT wrote %1 of %2 bytes").arg(written.value()).arg(payload.size()));
    return Done{};
}

Status CrazyradioDongle::broadcast(std::span<const std::uint8_t> payload)
{
    if (!m_firmware.broadcasts())
        return error(QStringLiteral("cannot broadcast: %1").arg(m_firmware.describe()));
    if (auto s = setAddress(kBroadcastAddress); !s)
        return s;
    if (auto s = setArc(0); !s)
        return s;
    if (auto s = setAckEnabled(false); !s)
        return s;
    return sendNoAck(payload);
}

} // namespace swarm::radio
