#pragma once

#include "radio/CrazyradioDongle.h"
#include "radio/RadioLink.h"
#include "radio/RadioUri.h"
#include "util/Clock.h"

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

namespace swarm::radio {

struct CrazyradioLinkSettings
{
    /// Packets waiting per drone. Small on purpose: a setpoint that waited several ticks is worse
    /// than none, so a slow dongle refuses (and counts) rather than delays.
    std::size_t queueCapacity = 4;
    std::size_t broadcastCapacity = 16;
    std::size_t replyCapacity = 4096;
    /// Power, ARC and ARD for every dongle; channel, rate and address come from the URIs.
    DongleSettings radio;
    DongleTimeouts timeouts;
    /// How long the destructor waits for the radio threads (each is inside at most one exchange,
    /// i.e. at most three control transfers and two bulk transfers with their timeouts).
    std::chrono::milliseconds stopTimeout{1000};
};

/**
 * The RadioLink over real Crazyradios: N drones, each a radio URI, on one or more dongles
 * (docs/architecture.md, Threads). One radio thread per dongle serves that dongle's drones round-robin from
 * bounded per-drone queues, broadcasts first (as crazyflie-link-cpp does); per exchange it
 * switches the address (and acks/ARC after a broadcast) only when needed, then does the bulk OUT
 * and IN of crazyradio-firmware usb_radio_protocol.md. Replies go to one bounded queue that poll() empties.
 *
 * Threading: send, broadcast, poll and statistics belong to one thread (the engine's); the
 * statistics are updated in poll() from the replies, so they need no lock. Drones sharing a dongle
 * must share its channel and data rate (cflib's swarm rule,
 * docs/user-guides/sbs_swarm_interface.md): create() refuses otherwise. Without traffic nothing is
 * sent (no idle null-packet polling yet).
 */
class CrazyradioLink final : public RadioLink
{
public:
    /// Opens dongle `index`: the real one (open) or an emulation (tests).
    using TransportFactory = std::function<Result<std::unique_ptr<UsbTransport>>(int dongleIndex)>;

    /// Opens the dongles through libusb: index i is the i-th Crazyradio of scanCrazyradios() that
    /// is not in its bootloader. Configures them and starts the radio threads.
    static Result<std::unique_ptr<CrazyradioLink>> open(const std::vector<RadioUri> &drones,
                                                        const CrazyradioLinkSettings &settings = {},
                                                        std::shared_ptr<const Clock> clock = {});
    /// Opens each dongle through `factory` and configures it; the threads start with start().
    /// Errors name the URI or the dongle and the field. `clock` stamps every exchange (the radio
    /// threads read it); without one, steady time since create().
    static Result<std::unique_ptr<CrazyradioLink>> create(const std::vector<RadioUri> &drones,
                                                          const TransportFactory &factory,
                                                          const CrazyradioLinkSettings &settings = {},
                                                          std::shared_ptr<const Clock> clock = {});
    ~CrazyradioLink() override;
    CrazyradioLink(const CrazyradioLink &) = delete;
    CrazyradioLink &operator=(const CrazyradioLink &) = delete;

    /// Starts one radio thread per dongle (once).
    void start();
    /// Asks the radio threads to stop and waits at most `timeout` for them; queued packets are
    /// dropped. False when a thread was still inside a transfer: it is detached and finishes on its
    /// own (it owns everything it touches), it is never killed.
    bool stop(std::chrono::milliseconds timeout);

    std::size_t droneCount() const override { return m_drones.size(); }
    bool send(int drone, const crtp::Packet &packet) override;
    bool broadcast(const crtp::Packet &packet) override;
    bool poll(LinkReply &reply) override;
    const LinkStatistics &statistics(int drone) const override;
    int dongleOf(int drone) const override { return m_drones.at(static_cast<std::size_t>(drone)).dongle; }
    /// The dongle's exchanges are synchronous (USB out, radio, ack, USB in): an exchange takes
    /// its round trip, averaged over the dongle's drones.
    double exchangeTime(int dongle) const override;

    std::size_t dongleCount() const { return m_dongles.size(); }
    /// Failed USB transfers on a dongle (each also counts as a lost exchange for its drone).
    std::uint64_t usbErrors(int dongle) const;
    /// The newest of them, naming the dongle and the transfer (libusb's error name); empty
    /// before the first.
    QString lastUsbError(int dongle) const;
    std::uint64_t broadcastsSent(int dongle) const;
    /// Replies lost because poll() was not called often enough.
    std::uint64_t repliesDropped() const;

    struct DongleThread;
    struct Replies;

private:
    struct Drone
    {
        RadioUri uri;
        int dongle = 0; ///< index into m_dongles
        int slot = 0;   ///< index among that dongle's drones
    };

    CrazyradioLink(std::vector<Drone> drones, std::shared_ptr<const Clock> clock,
                   const CrazyradioLinkSettings &settings);

    std::vector<Drone> m_drones;
    std::vector<LinkStatistics> m_statistics;
    std::vector<std::shared_ptr<DongleThread>> m_dongles;
    std::shared_ptr<Replies> m_replies;
    std::shared_ptr<const Clock> m_clock;
    CrazyradioLinkSettings m_settings;
    bool m_started = false;
};

} // namespace swarm::radio
