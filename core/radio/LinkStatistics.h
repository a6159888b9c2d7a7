#pragma once

#include <array>
#include <cstdint>

namespace swarm::radio {

/// Per-drone link health, computed the same way for the simulated and the real radio.
/// Link quality follows cflib (radio_link_statistics.py): the mean of (10 - retries) x 10 over
/// the last 100 acked packets, so 100 % means no retransmissions; unacked packets do not enter it.
/// The ack rate is over the last 100 exchanges, acked or not: a link that just died shows it
/// within a tenth of a second at 100 Hz, however long it was good before (the pre-flight check
/// at the authorisation reads it).
class LinkStatistics
{
public:
    void recordSent() { ++m_sent; }
    void recordQueueFull() { ++m_queueFull; }
    /// One finished exchange; roundTrip [s] is the time from leaving the queue to the reply.
    void recordReply(bool acked, int retries, double roundTrip);

    std::uint64_t sent() const { return m_sent; }
    std::uint64_t acked() const { return m_acked; }
    std::uint64_t lost() const { return m_lost; }
    std::uint64_t queueFull() const { return m_queueFull; }
    /// Consecutive unacked exchanges; cflib disconnects at 100.
    int consecutiveLost() const { return m_consecutiveLost; }
    /// 0..100 %, 100 until the first ack.
    double linkQuality() const;
    /// Retransmissions per acked packet over the same window, the count link quality is made of.
    double meanRetries() const { return (100.0 - linkQuality()) / 10.0; }
    /// Share of the last kWindow exchanges acked, 1 before the first.
    double ackRate() const;
    /// Exponentially averaged round trip of acked exchanges [s].
    double meanRoundTrip() const { return m_meanRoundTrip; }

    static constexpr std::size_t kWindow = 100;

private:
    void recordInWindow(bool acked);

    std::array<std::uint8_t, kWindow> m_quality{};
    std::size_t m_qualityCount = 0;
    std::size_t m_qualityNext = 0;
    std::uint32_t m_qualitySum = 0;
    std::array<bool, kWindow> m_ackedWindow{};
    std::size_t m_windowCount = 0;
    std::size_t m_windowNext = 0;
    std::size_t m_windowAcked = 0;
    std::uint64_t m_sent = 0, m_acked = 0, m_lost = 0, m_queueFull = 0;
    int m_consecutiveLost = 0;
    double m_meanRoundTrip = 0.0;
};

} // namespace swarm::radio
