#pragma once

#include "radio/RadioLink.h"
#include "util/BoundedQueue.h"
#include "sim/SimulatedCrazyflie.h"
#include "sim/SimulationSettings.h"

#include <cstdint>
#include <queue>
#include <random>
#include <vector>

namespace swarm::sim {

/// Simulated Crazyradio dongles and the air between them and the drones, behind the same
/// RadioLink the real driver implements. Each dongle serves its queue one exchange at a time
/// within a packet budget; each radio attempt is lost with a probability in each direction and
/// retried up to ARC times; the Crazyflie receives the bytes after the uplink latency and its
/// ack returns after the downlink latency. Deterministic for a seed.
class SimulatedRadio final : public radio::RadioLink
{
public:
    SimulatedRadio(std::vector<SimulatedCrazyflie *> drones, const RadioSettings &settings, std::uint64_t seed);

    std::size_t droneCount() const override { return m_drones.size(); }
    bool send(int drone, const crtp::Packet &packet) override;
    bool broadcast(const crtp::Packet &packet) override;
    bool poll(radio::LinkReply &reply) override;
    const radio::LinkStatistics &statistics(int drone) const override;
    int dongleOf(int drone) const override;
    double exchangeTime(int dongle) const override;

    /// Runs every exchange, delivery and reply due up to time t [s]; packets sent after this call
    /// leave their queue no earlier than t.
    void advanceTo(double t);

    /// Fault injection: while on, every attempt through that dongle (-1: all dongles) is lost.
    void setBlackout(int dongle, bool on);

    std::uint64_t attempts() const { return m_attempts; }
    std::uint64_t attemptsLost() const { return m_attemptsLost; }
    std::uint64_t repliesDropped() const { return m_repliesDropped; }

private:
    struct Outgoing
    {
        int drone = -1; ///< -1 for a broadcast
        crtp::Packet packet;
        double queuedAt = 0.0;
    };
    struct Dongle
    {
        explicit Dongle(std::size_t capacity) : queue(capacity) {}
        BoundedQueue<Outgoing> queue;
        double busyUntil = 0.0;
        double busyTotal = 0.0;     ///< s of exchanges so far ...
        std::uint64_t exchanges = 0; ///< ... and how many
        bool blackout = false;
        std::vector<int> drones;
    };
    enum class EventKind { Deliver, DeliverBroadcast, Reply };
    struct Event
    {
        double time = 0.0;
        std::uint64_t sequence = 0;
        EventKind kind = EventKind::Deliver;
        bool carriesAck = false; ///< Deliver: this attempt's ack reaches the station
        crtp::Packet packet;
        radio::LinkReply reply;
    };
    struct Later
    {
        bool operator()(const Event &a, const Event &b) const
        {
            return a.time != b.time ? a.time > b.time : a.sequence > b.sequence;
        }
    };

    bool attemptSucceeds(const Dongle &dongle);
    void startExchange(Dongle &dongle, double start);
    void process(Event event);
    void schedule(Event event);
    double now() const { return m_now; }

    std::vector<SimulatedCrazyflie *> m_drones;
    std::vector<radio::LinkStatistics> m_statistics;
    std::vector<Dongle> m_dongles;
    RadioSettings m_settings;
    std::priority_queue<Event, std::vector<Event>, Later> m_events;
    BoundedQueue<radio::LinkReply> m_replies;
    std::mt19937_64 m_random;
    std::uniform_real_distribution<double> m_uniform{0.0, 1.0};
    double m_now = 0.0;
    std::uint64_t m_sequence = 0;
    std::uint64_t m_attempts = 0, m_attemptsLost = 0, m_repliesDropped = 0;
};

} // namespace swarm::sim
