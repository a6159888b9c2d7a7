#pragma once

// A Crazyradio PA emulated at the USB-transfer level, for the driver's tests: it answers the same
// control requests, bulk OUT and bulk IN transfers with the byte layouts of the dongle firmware
// (crazyradio-firmware docs/functional-areas/usb_radio_protocol.md request table and IN reply,
// firmware/src/main.c no-ack mode), and has Crazyflies in "the air" that ack when the dongle's
// channel, rate and address match theirs.

#include "radio/CrazyradioProtocol.h"
#include "radio/UsbTransport.h"

#include <QByteArray>

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace swarm::radio::test {

class EmulatedCrazyradio : public std::enable_shared_from_this<EmulatedCrazyradio>
{
public:
    /// A Crazyflie in range: acks unicast packets on its address, channel and rate after
    /// `retries` retransmissions (if that is within the dongle's ARC), with `ackPayload`.
    struct Drone
    {
        RadioAddress address = kDefaultAddress;
        int channel = 80;
        DataRate rate = DataRate::Rate2M;
        int retries = 0;
        bool dropAcks = false;
        QByteArray ackPayload = QByteArray::fromHex("F3");  // the nRF's empty ack (nrf esb.c)
        std::vector<QByteArray> received;                   // every radio packet it heard
        /// A Crazyflie behind the emulation (e.g. sim::SimulatedCrazyflie): given each unicast
        /// packet it acks, returns that ack's payload instead of `ackPayload`. Called on the
        /// radio thread, under the emulation's lock.
        std::function<QByteArray(const QByteArray &packet)> respond;
    };
    /// One radio packet the dongle transmitted, with the radio state at that moment.
    struct Transmission
    {
        QByteArray bytes;
        RadioAddress address{};
        int channel = 0;
        DataRate rate = DataRate::Rate2M;
        bool ack = true;
        int arc = 0;
    };
    /// One control transfer as it arrived: the SETUP fields and the OUT data stage.
    struct ControlRecord
    {
        QByteArray setup; // 8 bytes, as UsbSetup::bytes() lays them out
        QByteArray data;
    };

    /// bcdDevice 0x9955: Crazyswarm's PA build (broadcast and two-packet mode).
    static std::shared_ptr<EmulatedCrazyradio> create(std::uint16_t bcdDevice = 0x9955,
                                                      QString name = QStringLiteral("emulated Crazyradio"));

    /// A transport that forwards to this emulation (and keeps it alive).
    std::unique_ptr<UsbTransport> transport();

    int addDrone(const Drone &drone);
    void setDropAcks(int drone, bool drop);
    void setRetries(int drone, int retries);
    /// Every bulk IN answers only after this long (a slow USB host); longer than the transfer's
    /// timeout means LIBUSB_ERROR_TIMEOUT after the timeout.
    void setInDelay(std::chrono::milliseconds delay);
    /// After `after` more transfers of any kind, the next `count` fail with this libusb error name.
    void failTransfers(int count, const char *libusbErrorName, int after = 0);
    /// Transfers failed so far by failTransfers().
    int failedTransfers() const;

    // What the firmware state is and what it saw; all under the lock, so safe while a radio
    // thread runs.
    int channel() const;
    DataRate rate() const;
    RadioAddress address() const;
    int power() const;
    int arc() const;
    int ard() const;
    bool ackEnabled() const;
    std::vector<ControlRecord> controls() const;
    std::vector<Transmission> transmissions() const;
    std::vector<QByteArray> received(int drone) const;
    int bulkInCount() const;
    void clearRecords();

    // The transfers (what the forwarding transport calls).
    QString name() const { return m_name; }
    std::uint16_t bcdDevice() const { return m_bcdDevice; }
    Status controlOut(const UsbSetup &setup, std::chrono::milliseconds timeout);
    Result<std::size_t> controlIn(const UsbSetup &setup, std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout);
    Result<std::size_t> bulkOut(std::uint8_t endpoint, std::span<const std::uint8_t> bytes, std::chrono::milliseconds timeout);
    Result<std::size_t> bulkIn(std::uint8_t endpoint, std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout);

private:
    EmulatedCrazyradio(std::uint16_t bcdDevice, QString name);
    Error usbError(const QString &transfer, const char *libusbErrorName) const;
    bool failing(const QString &transfer, Error &error);
    AckReplyBytes transmit(const QByteArray &packet);

    mutable std::mutex m_mutex;
    std::uint16_t m_bcdDevice;
    QString m_name;
    // nRF24 state, at the firmware's power-on defaults (usb_radio_protocol.md).
    int m_channel = 2;
    DataRate m_rate = DataRate::Rate2M;
    RadioAddress m_address = kDefaultAddress;
    int m_power = 3;
    int m_arc = 3;
    int m_ard = 0xA0;
    bool m_ack = true;
    bool m_carrier = false;

    std::vector<Drone> m_drones;
    std::deque<AckReplyBytes> m_pendingIn;
    std::vector<ControlRecord> m_controls;
    std::vector<Transmission> m_transmissions;
    std::chrono::milliseconds m_inDelay{0};
    int m_failCount = 0;
    int m_failAfter = 0;
    const char *m_failName = "LIBUSB_ERROR_IO";
    int m_bulkIns = 0;
    int m_failed = 0;
};

} // namespace swarm::radio::test
