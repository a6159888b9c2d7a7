#include "EmulatedCrazyradio.h"

#include <algorithm>
#include <thread>

namespace swarm::radio::test {

namespace {

// The request table of crazyradio-firmware usb_radio_protocol.md, written out here rather than
// taken from the code under test.
constexpr std::uint8_t kVendorOut = 0x40;
constexpr std::uint8_t kSetChannel = 0x01, kSetAddress = 0x02, kSetRate = 0x03, kSetPower = 0x04,
                       kSetArd = 0x05, kSetArc = 0x06, kAckEnable = 0x10, kSetCarrier = 0x20;
constexpr int kLastChannel = 125;
constexpr std::size_t kRadioPayload = 32;

class ForwardingTransport final : public UsbTransport
{
public:
    explicit ForwardingTransport(std::shared_ptr<EmulatedCrazyradio> radio) : m_radio(std::move(radio)) {}

    QString deviceName() const override { return m_radio->name(); }
    std::uint16_t deviceVersion() const override { return m_radio->bcdDevice(); }
    Status controlOut(const UsbSetup &setup, std::chrono::milliseconds timeout) override
    {
        return m_radio->controlOut(setup, timeout);
    }
    Result<std::size_t> controlIn(const UsbSetup &setup, std::span<std::uint8_t> buffer,
                                  std::chrono::milliseconds timeout) override
    {
        return m_radio->controlIn(setup, buffer, timeout);
    }
    Result<std::size_t> bulkOut(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                                std::chrono::milliseconds timeout) override
    {
        return m_radio->bulkOut(endpoint, bytes, timeout);
    }
    Result<std::size_t> bulkIn(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                               std::chrono::milliseconds timeout) override
    {
        return m_radio->bulkIn(endpoint, buffer, timeout);
    }

private:
    std::shared_ptr<EmulatedCrazyradio> m_radio;
};

QByteArray toBytes(std::span<const std::uint8_t> bytes)
{
    return QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size()));
}

} // namespace

std::shared_ptr<EmulatedCrazyradio> EmulatedCrazyradio::create(std::uint16_t bcdDevice, QString name)
{
    return std::shared_ptr<EmulatedCrazyradio>(new EmulatedCrazyradio(bcdDevice, std::move(name)));
}

EmulatedCrazyradio::EmulatedCrazyradio(std::uint16_t bcdDevice, QString name)
    : m_bcdDevice(bcdDevice), m_name(std::move(name))
{
}

std::unique_ptr<UsbTransport> EmulatedCrazyradio::transport()
{
    return std::make_unique<ForwardingTransport>(shared_from_this());
}

int EmulatedCrazyradio::addDrone(const Drone &drone)
{
    std::lock_guard lock(m_mutex);
    m_drones.push_back(drone);
    return static_cast<int>(m_drones.size()) - 1;
}

void EmulatedCrazyradio::setDropAcks(int drone, bool drop)
{
    std::lock_guard lock(m_mutex);
    m_drones.at(static_cast<std::size_t>(drone)).dropAcks = drop;
}

void EmulatedCrazyradio::setRetries(int drone, int retries)
{
    std::lock_guard lock(m_mutex);
    m_drones.at(static_cast<std::size_t>(drone)).retries = retries;
}

void EmulatedCrazyradio::setInDelay(std::chrono::milliseconds delay)
{
    std::lock_guard lock(m_mutex);
    m_inDelay = delay;
}

void EmulatedCrazyradio::failTransfers(int count, const char *libusbErrorName, int after)
{
    std::lock_guard lock(m_mutex);
    m_failCount = count;
    m_failAfter = after;
    m_failName = libusbErrorName;
}

int EmulatedCrazyradio::channel() const { std::lock_guard lock(m_mutex); return m_channel; }
DataRate EmulatedCrazyradio::rate() const { std::lock_guard lock(m_mutex); return m_rate; }
RadioAddress EmulatedCrazyradio::address() const { std::lock_guard lock(m_mutex); return m_address; }
int EmulatedCrazyradio::power() const { std::lock_guard lock(m_mutex); return m_power; }
int EmulatedCrazyradio::arc() const { std::lock_guard lock(m_mutex); return m_arc; }
int EmulatedCrazyradio::ard() const { std::lock_guard lock(m_mutex); return m_ard; }
bool EmulatedCrazyradio::ackEnabled() const { std::lock_guard lock(m_mutex); return m_ack; }
int EmulatedCrazyradio::failedTransfers() const { std::lock_guard lock(m_mutex); return m_failed; }
int EmulatedCrazyradio::bulkInCount() const { std::lock_guard lock(m_mutex); return m_bulkIns; }

std::vector<EmulatedCrazyradio::ControlRecord> EmulatedCrazyradio::controls() const
{
    std::lock_guard lock(m_mutex);
    return m_controls;
}

std::vector<EmulatedCrazyradio::Transmission> EmulatedCrazyradio::transmissions() const
{
    std::lock_guard lock(m_mutex);
    return m_transmissions;
}

std::vector<QByteArray> EmulatedCrazyradio::received(int drone) const
{
    std::lock_guard lock(m_mutex);
    return m_drones.at(static_cast<std::size_t>(drone)).received;
}

void EmulatedCrazyradio::clearRecords()
{
    std::lock_guard lock(m_mutex);
    m_controls.clear();
    m_transmissions.clear();
    m_bulkIns = 0;
    for (Drone &d : m_drones)
        d.received.clear();
}

Error EmulatedCrazyradio::usbError(const QString &transfer, const char *libusbErrorName) const
{
    // Shaped like LibusbTransport's errors: device, transfer, libusb's error name.
    return makeError(m_name, QStringLiteral("%1: %2").arg(transfer, QLatin1String(libusbErrorName)));
}

bool EmulatedCrazyradio::failing(const QString &transfer, Error &error)
{
    if (m_failCount <= 0)
        return false;
    if (m_failAfter > 0) {
        --m_failAfter;
        return false;
    }
    --m_failCount;
    ++m_failed;
    error = usbError(transfer, m_failName);
    return true;
}

Status EmulatedCrazyradio::controlOut(const UsbSetup &setup, std::chrono::milliseconds)
{
    std::lock_guard lock(m_mutex);
    const auto bytes = setup.bytes();
    const auto data = setup.dataStage();
    m_controls.push_back({toBytes(bytes), toBytes(data)});
    Error error;
    if (failing(QStringLiteral("control request 0x%1").arg(setup.request, 2, 16, QLatin1Char('0')), error))
        return error;
    if (setup.requestType != kVendorOut)
        return usbError(QStringLiteral("control request"), "LIBUSB_ERROR_PIPE"); // the firmware stalls
    const int value = setup.value;
    // Out-of-range values are ignored by the firmware, not refused (usb_radio_protocol.md): the state stays.
    switch (setup.request) {
    case kSetChannel:
        if (value <= kLastChannel)
            m_channel = value;
        break;
    case kSetAddress:
        // The PA takes 3-5 address bytes; this emulation only models 5-byte addresses.
        if (data.size() == m_address.size())
            std::copy(data.begin(), data.end(), m_address.begin());
        break;
    case kSetRate:
        if (value < 3)
            m_rate = static_cast<DataRate>(value);
        break;
    case kSetPower:
        m_power = value & 0x03; // masked to 2 bits
        break;
    case kSetArd:
        m_ard = value;
        break;
    case kSetArc:
        // The nRF24's ARC field is 4 bits (0-15); larger values are taken as ignored here.
        if (value <= 15)
            m_arc = value;
        break;
    case kAckEnable:
        m_ack = value != 0;
        break;
    case kSetCarrier:
        m_carrier = value != 0;
        break;
    default:
        return usbError(QStringLiteral("control request 0x%1").arg(setup.request, 2, 16, QLatin1Char('0')),
                        "LIBUSB_ERROR_PIPE");
    }
    return Done{};
}

Result<std::size_t> EmulatedCrazyradio::controlIn(const UsbSetup &setup, std::span<std::uint8_t>,
                                                  std::chrono::milliseconds)
{
    // The driver reads nothing over EP0 (firmware channel scan is unused, as in cflib); stall.
    return usbError(QStringLiteral("control request 0x%1 IN").arg(setup.request, 2, 16, QLatin1Char('0')),
                    "LIBUSB_ERROR_PIPE");
}

AckReplyBytes EmulatedCrazyradio::transmit(const QByteArray &packet)
{
    m_transmissions.push_back({packet, m_address, m_channel, m_rate, m_ack, m_arc});
    AckReplyBytes reply;
    reply.size = 1; // a bare 0x00: no ack (crazyradio-firmware main.c)
    for (Drone &drone : m_drones) {
        if (drone.channel != m_channel || drone.rate != m_rate)
            continue;
        if (m_address == kBroadcastAddress) { // heard by all, never acked (nrf esb.c)
            drone.received.push_back(packet);
            continue;
        }
        if (drone.address != m_address)
            continue;
        drone.received.push_back(packet);
        if (!m_ack || drone.dropAcks || drone.retries > m_arc)
            continue;
        // Status: retransmissions in bits 7..4, power detector (strong ack) bit 1, ack bit 0.
        reply.data[0] = static_cast<std::uint8_t>((drone.retries << 4) | 0x02 | 0x01);
        const QByteArray payload = drone.respond ? drone.respond(packet) : drone.ackPayload;
        const auto n = std::min<std::size_t>(static_cast<std::size_t>(payload.size()), kRadioPayload);
        std::copy_n(payload.constData(), n, reinterpret_cast<char *>(reply.data.data()) + 1);
        reply.size = static_cast<std::uint8_t>(1 + n);
    }
    return reply;
}

Result<std::size_t> EmulatedCrazyradio::bulkOut(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                                                std::chrono::milliseconds)
{
    std::lock_guard lock(m_mutex);
    Error error;
    if (failing(QStringLiteral("bulk OUT 0x%1").arg(endpoint, 2, 16, QLatin1Char('0')), error))
        return error;
    if (endpoint != kBulkOutEndpoint)
        return usbError(QStringLiteral("bulk OUT 0x%1").arg(endpoint, 2, 16, QLatin1Char('0')), "LIBUSB_ERROR_PIPE");
    const QByteArray all = toBytes(bytes);
    if (m_ack) {
        // With acks the firmware sends at most 32 bytes and answers on EP1 IN.
        m_pendingIn.push_back(transmit(all.left(static_cast<qsizetype>(kRadioPayload))));
    } else if (static_cast<std::size_t>(all.size()) > kRadioPayload && m_bcdDevice >= 0x9955) {
        // 99.55+: a long no-ack transfer is two radio packets, the two halves (crazyradio-firmware main.c).
        const qsizetype half = all.size() / 2;
        transmit(all.left(half));
        transmit(all.mid(half));
    } else {
        transmit(all.left(static_cast<qsizetype>(kRadioPayload))); // no IN transaction follows
    }
    return bytes.size();
}

Result<std::size_t> EmulatedCrazyradio::bulkIn(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                                               std::chrono::milliseconds timeout)
{
    std::chrono::milliseconds delay;
    {
        std::lock_guard lock(m_mutex);
        ++m_bulkIns;
        delay = m_inDelay;
        if (m_pendingIn.empty())
            delay = timeout; // nothing will come: libusb waits out the timeout
    }
    std::this_thread::sleep_for(std::min(delay, timeout));
    std::lock_guard lock(m_mutex);
    Error error;
    const QString transfer = QStringLiteral("bulk IN 0x%1").arg(endpoint, 2, 16, QLatin1Char('0'));
    if (failing(transfer, error))
        return error;
    if (endpoint != kBulkInEndpoint)
        return usbError(transfer, "LIBUSB_ERROR_PIPE");
    if (delay >= timeout || m_pendingIn.empty()) {
        // A real dongle would still hold the late reply and hand it to the next read; the
        // emulation drops it so that one slow read does not shift every later reply.
        if (!m_pendingIn.empty())
            m_pendingIn.pop_front();
        return usbError(transfer, "LIBUSB_ERROR_TIMEOUT");
    }
    const AckReplyBytes reply = m_pendingIn.front();
    m_pendingIn.pop_front();
    const std::size_t n = std::min<std::size_t>(reply.size, buffer.size());
    std::copy_n(reply.data.begin(), n, buffer.begin());
    return n;
}

} // namespace swarm::radio::test
