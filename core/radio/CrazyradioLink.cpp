#include "radio/CrazyradioLink.h"

#include "util/BoundedQueue.h"
#include "radio/CrazyradioScanner.h"
#include "radio/LibusbTransport.h"
#include "radio/RadioLogging.h"

#include <atomic>
#include <cassert>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

namespace swarm::radio {

namespace {

constexpr std::uint64_t kLogEveryNthError = 100;
// Without traffic a radio thread sleeps this long before checking its stop flag again; stop()
// also wakes it at once.
constexpr std::chrono::milliseconds kIdleWait{100};

} // namespace

struct CrazyradioLink::Replies
{
    explicit Replies(std::size_t capacity) : ring(capacity) {}
    std::mutex mutex;
    BoundedQueue<LinkReply> ring;
    std::uint64_t dropped = 0; // under mutex
};

struct CrazyradioLink::DongleThread
{
    // A member type, not in the anonymous namespace: a field of this externally linked struct
    // must not have an internal-linkage type (-Wsubobject-linkage in a unity build).
    struct Outgoing
    {
        crtp::Packet packet;
    };

    DongleThread(std::unique_ptr<CrazyradioDongle> d, std::size_t broadcastCapacity, std::shared_ptr<Replies> r,
                 std::shared_ptr<const Clock> c)
        : dongle(std::move(d)), broadcasts(broadcastCapacity), replies(std::move(r)), clock(std::move(c))
    {
    }

    void run();
    bool takeNext(int &slot, crtp::Packet &packet);
    void exchange(int slot, const crtp::Packet &packet);
    void sendBroadcast(const crtp::Packet &packet);
    void countError(const Error &error);

    std::unique_ptr<CrazyradioDongle> dongle;
    std::vector<int> drones;               // link drone index per slot
    std::vector<RadioAddress> addresses;   // per slot
    std::vector<BoundedQueue<Outgoing>> queues; // per slot, under mutex

    std::mutex mutex;
    std::condition_variable wake;
    BoundedQueue<crtp::Packet> broadcasts; // under mutex
    std::size_t nextSlot = 0;             // round-robin cursor, radio thread only
    bool stopRequested = false;           // under mutex

    std::mutex finishedMutex;
    std::condition_variable finishedChanged;
    bool finished = false; // under finishedMutex

    std::atomic<std::uint64_t> usbErrors{0};
    mutable std::mutex errorMutex;
    QString lastError; // under errorMutex
    std::atomic<std::uint64_t> broadcastsSent{0};
    std::shared_ptr<Replies> replies;
    std::shared_ptr<const Clock> clock;
    std::thread thread;
};

bool CrazyradioLink::DongleThread::takeNext(int &slot, crtp::Packet &packet)
{
    std::unique_lock lock(mutex);
    const auto pending = [this] {
        if (stopRequested || !broadcasts.empty())
            return true;
        for (const auto &queue : queues)
            if (!queue.empty())
                return true;
        return false;
    };
    wake.wait_for(lock, kIdleWait, pending);
    if (stopRequested)
        return false;
    // Broadcasts first: they carry what every drone needs at once (crazyflie-link-cpp gives them
    // priority, src/CrazyradioThread.cpp). Then the next drone after the last one served that has
    // something queued.
    if (!broadcasts.empty()) {
        slot = -1;
        packet = broadcasts.pop();
        return true;
    }
    for (std::size_t k = 0; k < queues.size(); ++k) {
        const std::size_t s = (nextSlot + k) % queues.size();
        if (!queues[s].empty()) {
            slot = static_cast<int>(s);
            packet = queues[s].pop().packet;
            nextSlot = (s + 1) % queues.size();
            return true;
        }
    }
    slot = -2; // woke up without work
    return true;
}

void CrazyradioLink::DongleThread::run()
{
    for (;;) {
        int slot = -2;
        crtp::Packet packet;
        if (!takeNext(slot, packet))
            break;
        if (slot == -1)
            sendBroadcast(packet);
        else if (slot >= 0)
            exchange(slot, packet);
    }
    std::lock_guard lock(finishedMutex);
    finished = true;
    finishedChanged.notify_all();
}

void CrazyradioLink::DongleThread::countError(const Error &error)
{
    const std::uint64_t n = ++usbErrors;
    {
        const std::lock_guard lock(errorMutex);
        lastError = error.toString();
    }
    if (n == 1 || n % kLogEveryNthError == 0)
        qCWarning(lcRadio).noquote() << error.toString() << QStringLiteral("(USB error %1 on this dongle)").arg(n);
}

void CrazyradioLink::DongleThread::sendBroadcast(const crtp::Packet &packet)
{
    if (auto sent = dongle->broadcast(packet.bytes()); !sent)
        countError(sent.error());
    else
        ++broadcastsSent;
}

void CrazyradioLink::DongleThread::exchange(int slot, const crtp::Packet &packet)
{
    LinkReply reply;
    reply.drone = drones[static_cast<std::size_t>(slot)];
    reply.sentAt = clock->now();
    auto ack = dongle->sendPacketTo(addresses[static_cast<std::size_t>(slot)], packet.bytes());
    reply.receivedAt = clock->now();
    if (ack) {
        reply.acked = ack.value().acked;
        reply.retries = ack.value().retries;
        reply.hasPayload = ack.value().hasPayload;
        reply.payload = ack.value().payload;
    } else {
        // A failed transfer is a lost exchange for the drone; the error is counted and logged.
        countError(ack.error());
        reply.acked = false;
        reply.retries = dongle->settings().arc;
    }
    std::lock_guard lock(replies->mutex);
    if (!replies->ring.push(reply))
        ++replies->dropped;
}

// ---------------------------------------------------------------- the link

CrazyradioLink::CrazyradioLink(std::vector<Drone> drones, std::shared_ptr<const Clock> clock,
                               const CrazyradioLinkSettings &settings)
    : m_drones(std::move(drones)), m_statistics(m_drones.size()),
      m_replies(std::make_shared<Replies>(settings.replyCapacity)), m_clock(std::move(clock)), m_settings(settings)
{
}

Result<std::unique_ptr<CrazyradioLink>> CrazyradioLink::create(const std::vector<RadioUri> &uris,
                                                               const TransportFactory &factory,
                                                               const CrazyradioLinkSettings &settings,
                                                               std::shared_ptr<const Clock> clock)
{
    if (uris.empty())
        return makeError(QStringLiteral("Crazyradio link"), QStringLiteral("no drones to connect"));
    // Group the drones by dongle index, in order of first use. Drones on one dongle share its
    // channel and rate (cflib sbs_swarm_interface.md); two drones with one address would be one Crazyflie.
    std::map<int, std::size_t> dongleOfIndex;
    std::vector<const RadioUri *> firstOnDongle;
    std::vector<Drone> drones;
    for (const RadioUri &uri : uris) {
        auto [it, added] = dongleOfIndex.emplace(uri.dongleIndex, firstOnDongle.size());
        if (added)
            firstOnDongle.push_back(&uri);
        const RadioUri &first = *firstOnDongle[it->second];
        if (uri.channel != first.channel || uri.rate != first.rate)
            return makeError(uri.toString(), QStringLiteral("dongle %1 already serves %2 on another channel or data "
                                                            "rate; drones sharing a dongle must share both")
                                                 .arg(uri.dongleIndex).arg(first.toString()));
        for (const Drone &d : drones)
            if (d.uri.dongleIndex == uri.dongleIndex && d.uri.address == uri.address)
                return makeError(uri.toString(), QStringLiteral("the same address as drone %1 on the same dongle")
                                                     .arg(&d - drones.data()));
        drones.push_back(Drone{uri, static_cast<int>(it->second), 0});
    }

    if (!clock)
        clock = std::make_shared<const SteadyClock>();
    std::unique_ptr<CrazyradioLink> link(new CrazyradioLink(drones, std::move(clock), settings));
    for (const RadioUri *first : firstOnDongle) {
        auto transport = factory(first->dongleIndex);
        if (!transport)
            return transport.error();
        auto dongle = std::make_unique<CrazyradioDongle>(std::move(transport).value(), settings.timeouts);
        DongleSettings radio = settings.radio;
        radio.channel = first->channel;
        radio.rate = first->rate;
        radio.address = first->address;
        radio.ackEnabled = true;
        if (auto configured = dongle->configure(radio); !configured)
            return makeError(first->toString(), configured.error().toString());
        link->m_dongles.push_back(std::make_shared<DongleThread>(std::move(dongle), settings.broadcastCapacity,
                                                                 link->m_replies, link->m_clock));
    }
    for (std::size_t i = 0; i < link->m_drones.size(); ++i) {
        Drone &drone = link->m_drones[i];
        DongleThread &thread = *link->m_dongles[static_cast<std::size_t>(drone.dongle)];
        drone.slot = static_cast<int>(thread.drones.size());
        thread.drones.push_back(static_cast<int>(i));
        thread.addresses.push_back(drone.uri.address);
        thread.queues.emplace_back(settings.queueCapacity);
    }
    for (const auto &thread : link->m_dongles)
        qCInfo(lcRadio).noquote() << thread->dongle->name() << "firmware" << thread->dongle->firmware().describe()
                                  << QStringLiteral("serves %1 drone(s) on channel %2").arg(thread->drones.size())
                                         .arg(thread->dongle->settings().channel);
    return link;
}

Result<std::unique_ptr<CrazyradioLink>> CrazyradioLink::open(const std::vector<RadioUri> &drones,
                                                             const CrazyradioLinkSettings &settings,
                                                             std::shared_ptr<const Clock> clock)
{
    auto scan = scanCrazyradios();
    if (!scan)
        return scan.error();
    std::vector<CrazyradioInfo> radios;
    for (const CrazyradioInfo &info : scan.value())
        if (!info.bootloader)
            radios.push_back(info);
    auto context = LibusbContext::create();
    if (!context)
        return context.error();
    const auto factory = [&](int index) -> Result<std::unique_ptr<UsbTransport>> {
        if (index < 0 || static_cast<std::size_t>(index) >= radios.size())
            return makeError(QStringLiteral("dongle %1").arg(index),
                             QStringLiteral("only %1 Crazyradio(s) found (swarmstation-cli radios lists them)")
                                 .arg(radios.size()));
        const CrazyradioInfo &info = radios[static_cast<std::size_t>(index)];
        if (!info.accessible)
            return makeError(usbDeviceName(info.bus, info.address), info.problem);
        auto transport = LibusbTransport::open(context.value(), info.bus, info.address);
        if (!transport)
            return transport.error();
        return std::unique_ptr<UsbTransport>(std::move(transport).value());
    };
    auto link = create(drones, factory, settings, std::move(clock));
    if (link)
        link.value()->start();
    return link;
}

CrazyradioLink::~CrazyradioLink()
{
    stop(m_settings.stopTimeout);
}

void CrazyradioLink::start()
{
    if (m_started)
        return;
    m_started = true;
    for (const std::shared_ptr<DongleThread> &dongle : m_dongles) {
        // The thread holds its own reference: after a stop that timed out it may outlive the link.
        dongle->thread = std::thread([dongle] { dongle->run(); });
    }
}

bool CrazyradioLink::stop(std::chrono::milliseconds timeout)
{
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (const std::shared_ptr<DongleThread> &dongle : m_dongles) {
        std::lock_guard lock(dongle->mutex);
        dongle->stopRequested = true;
        for (auto &queue : dongle->queues)
            queue.clear();
        dongle->broadcasts.clear();
        dongle->wake.notify_all();
    }
    bool all = true;
    for (const std::shared_ptr<DongleThread> &dongle : m_dongles) {
        if (!dongle->thread.joinable())
            continue;
        std::unique_lock lock(dongle->finishedMutex);
        if (dongle->finishedChanged.wait_until(lock, deadline, [&] { return dongle->finished; })) {
            lock.unlock();
            dongle->thread.join();
        } else {
            lock.unlock();
            qCWarning(lcRadio).noquote() << dongle->dongle->name() << "radio thread did not stop within"
                                         << timeout.count() << "ms; detaching it";
            dongle->thread.detach();
            all = false;
        }
    }
    return all;
}

bool CrazyradioLink::send(int drone, const crtp::Packet &packet)
{
    assert(drone >= 0 && static_cast<std::size_t>(drone) < m_drones.size());
    const Drone &d = m_drones[static_cast<std::size_t>(drone)];
    LinkStatistics &stats = m_statistics[static_cast<std::size_t>(drone)];
    DongleThread &dongle = *m_dongles[static_cast<std::size_t>(d.dongle)];
    {
        std::lock_guard lock(dongle.mutex);
        if (dongle.stopRequested || !dongle.queues[static_cast<std::size_t>(d.slot)].push(DongleThread::Outgoing{packet})) {
            stats.recordQueueFull();
            return false;
        }
    }
    dongle.wake.notify_one();
    stats.recordSent();
    return true;
}

bool CrazyradioLink::broadcast(const crtp::Packet &packet)
{
    bool all = true;
    for (const std::shared_ptr<DongleThread> &dongle : m_dongles) {
        {
            std::lock_guard lock(dongle->mutex);
            all = !dongle->stopRequested && dongle->broadcasts.push(packet) && all;
        }
        dongle->wake.notify_one();
    }
    return all;
}

bool CrazyradioLink::poll(LinkReply &reply)
{
    {
        std::lock_guard lock(m_replies->mutex);
        if (m_replies->ring.empty())
            return false;
        reply = m_replies->ring.pop();
    }
    m_statistics[static_cast<std::size_t>(reply.drone)].recordReply(reply.acked, reply.retries,
                                                                    reply.receivedAt - reply.sentAt);
    return true;
}

double CrazyradioLink::exchangeTime(int dongle) const
{
    double sum = 0.0;
    int measured = 0;
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        if (m_drones[i].dongle == dongle && m_statistics[i].meanRoundTrip() > 0.0) {
            sum += m_statistics[i].meanRoundTrip();
            ++measured;
        }
    }
    return measured == 0 ? 0.0 : sum / measured;
}

const LinkStatistics &CrazyradioLink::statistics(int drone) const
{
    return m_statistics.at(static_cast<std::size_t>(drone));
}

std::uint64_t CrazyradioLink::usbErrors(int dongle) const
{
    return m_dongles.at(static_cast<std::size_t>(dongle))->usbErrors.load();
}

QString CrazyradioLink::lastUsbError(int dongle) const
{
    const DongleThread &d = *m_dongles.at(static_cast<std::size_t>(dongle));
    const std::lock_guard lock(d.errorMutex);
    return d.lastError;
}

std::uint64_t CrazyradioLink::broadcastsSent(int dongle) const
{
    return m_dongles.at(static_cast<std::size_t>(dongle))->broadcastsSent.load();
}

std::uint64_t CrazyradioLink::repliesDropped() const
{
    std::lock_guard lock(m_replies->mutex);
    return m_replies->dropped;
}

} // namespace swarm::radio
