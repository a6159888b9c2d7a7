#include "sim/SimulatedRadio.h"

#include <algorithm>
#include <cassert>

namespace swarm::sim {

namespace {
constexpr std::size_t kReplyCapacity = 4096;
}

SimulatedRadio::SimulatedRadio(std::vector<SimulatedCrazyflie *> drones, const RadioSettings &settings,
    std::uint64_t seed)
    : m_drones(std::move(drones)), m_statistics(m_drones.size()), m_settings(settings),
      m_replies(kReplyCapacity), m_random(seed)
{
    int dongleCount = 0;
    for (const SimulatedCrazyflie *drone : m_drones)
        dongleCount = std::max(dongleCount, drone->setup().dongle + 1);
    for (int i = 0; i < dongleCount; ++i)
        m_dongles.emplace_back(static_cast<std::size_t>(settings.queueCapacity));
    for (std::size_t i = 0; i < m_drones.size(); ++i)
        m_dongles[static_cast<std::size_t>(m_drones[i]->setup().dongle)].drones.push_back(static_cast<int>(i));
    std::vector<Event> storage;
    storage.reserve(m_drones.size() * 16 + 64);
    m_events = decltype(m_events)(Later{}, std::move(storage));
}

bool SimulatedRadio::send(int drone, const crtp::Packet &packet)
{
    assert(drone >= 0 && static_cast<std::size_t>(drone) < m_drones.size());
    radio::LinkStatistics &stats = m_statistics[static_cast<std::size_t>(drone)];
    Dongle &dongle = m_dongles[static_cast<std::size_t>(m_drones[static_cast<std::size_t>(drone)]->setup().dongle)];
    if (!dongle.queue.push(Outgoing{drone, packet, m_now})) {
        stats.recordQueueFull();
        return false;
    }
    stats.recordSent();
    return true;
}

bool SimulatedRadio::broadcast(const crtp::Packet &packet)
{
    bool all = true;
    for (Dongle &dongle : m_dongles)
        all = dongle.queue.push(Outgoing{-1, packet, m_now}) && all;
    return all;
}

bool SimulatedRadio::poll(radio::LinkReply &reply)
{
    if (m_replies.empty())
        return false;
    reply = m_replies.pop();
    return true;
}

int SimulatedRadio::dongleOf(int drone) const
{
    return m_drones.at(static_cast<std::size_t>(drone))->setup().dongle;
}

double SimulatedRadio::exchangeTime(int dongle) const
{
    const Dongle &d = m_dongles.at(static_cast<std::size_t>(dongle));
    return d.exchanges == 0 ? 0.0 : d.busyTotal / static_cast<double>(d.exchanges);
}

const radio::LinkStatistics &SimulatedRadio::statistics(int drone) const
{
    return m_statistics.at(static_cast<std::size_t>(drone));
}

void SimulatedRadio::setBlackout(int dongle, bool on)
{
    for (std::size_t i = 0; i < m_dongles.size(); ++i) {
        if (dongle < 0 || static_cast<std::size_t>(dongle) == i)
            m_dongles[i].blackout = on;
    }
}

bool SimulatedRadio::attemptSucceeds(const Dongle &dongle)
{
    ++m_attempts;
    const bool lost = dongle.blackout || m_uniform(m_random) < m_settings.lossProbability;
    if (lost)
        ++m_attemptsLost;
    return !lost;
}

void SimulatedRadio::schedule(Event event)
{
    event.sequence = m_sequence++;
    m_events.push(event);
}

void SimulatedRadio::startExchange(Dongle &dongle, double start)
{
    const Outgoing out = dongle.queue.pop();
    double occupied = 1.0 / m_settings.packetBudget;

    if (out.drone < 0) {
        // Broadcast: sent once, no ack, each drone hears it or not (crazyradio-firmware main.c, nrf esb.c).
        for (int drone : dongle.drones) {
            if (!attemptSucceeds(dongle))
                continue;
            Event e;
            e.time = start + m_settings.uplinkLatency;
            e.kind = EventKind::DeliverBroadcast;
            e.packet = out.packet;
            e.reply.drone = drone;
            schedule(e);
        }
        dongle.busyUntil = start + occupied;
        return;
    }

    // Unicast with automatic retransmission: every attempt whose uplink gets through reaches the
    // Crazyflie (without safelink the duplicates are processed too); the exchange ends at the
    // first attempt whose ack comes back.
    bool acked = false;
    int attempt = 0;
    for (; attempt <= m_settings.retransmissions; ++attempt) {
        const bool uplink = attemptSucceeds(dongle);
        const bool ack = uplink && attemptSucceeds(dongle);
        if (uplink) {
            Event e;
            e.time = start + m_settings.uplinkLatency + attempt * m_settings.retransmitDelay;
            e.kind = EventKind::Deliver;
            e.packet = out.packet;
            e.carriesAck = ack;
            e.reply.drone = out.drone;
            e.reply.sentAt = start;
            e.reply.retries = attempt;
            schedule(e);
        }
        if (ack) {
            acked = true;
            break;
        }
    }
    const int retries = std::min(attempt, m_settings.retransmissions);
    occupied += retries * m_settings.retransmitDelay;
    if (!acked) {
        Event e;
        e.time = start + m_settings.uplinkLatency + m_settings.downlinkLatency
            + m_settings.retransmissions * m_settings.retransmitDelay;
        e.kind = EventKind::Reply;
        e.reply.drone = out.drone;
        e.reply.sentAt = start;
        e.reply.acked = false;
        e.reply.retries = m_settings.retransmissions;
        schedule(e);
    }
    dongle.busyUntil = start + occupied;
    dongle.busyTotal += occupied;
    ++dongle.exchanges;
}

void SimulatedRadio::process(Event event)
{
    switch (event.kind) {
    case EventKind::DeliverBroadcast:
        m_drones[static_cast<std::size_t>(event.reply.drone)]->receiveBroadcast(event.packet, event.time);
        return;
    case EventKind::Deliver: {
        const crtp::Packet ackPayload =
            m_drones[static_cast<std::size_t>(event.reply.drone)]->receive(event.packet, event.time);
        if (!event.carriesAck)
            return; // this attempt's ack was lost: its payload is gone, as on the real radio
        Event reply;
        reply.time = event.time + m_settings.downlinkLatency;
        reply.kind = EventKind::Reply;
        reply.reply = event.reply;
        reply.reply.acked = true;
        reply.reply.hasPayload = true;
        reply.reply.payload = ackPayload;
        schedule(reply);
        return;
    }
    case EventKind::Reply: {
        event.reply.receivedAt = event.time;
        m_statistics[static_cast<std::size_t>(event.reply.drone)].recordReply(
            event.reply.acked, event.reply.retries, event.reply.receivedAt - event.reply.sentAt);
        if (!m_replies.push(event.reply))
            ++m_repliesDropped;
        return;
    }
    }
}

void SimulatedRadio::advanceTo(double t)
{
    for (;;) {
        // The earliest of: the next event, and each dongle's next exchange start.
        double next = m_events.empty() ? t + 1.0 : m_events.top().time;
        Dongle *startDongle = nullptr;
        for (Dongle &dongle : m_dongles) {
            if (dongle.queue.empty())
                continue;
            const double start = std::max(dongle.busyUntil, dongle.queue.front().queuedAt);
            if (start < next) {
                next = start;
                startDongle = &dongle;
            }
        }
        if (next > t)
            break;
        m_now = next;
        if (startDongle) {
            startExchange(*startDongle, next);
        } else {
            Event event = m_events.top();
            m_events.pop();
            process(event);
        }
    }
    m_now = t;
}

} // namespace swarm::sim
