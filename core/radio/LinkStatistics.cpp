#include "radio/LinkStatistics.h"

#include <algorithm>

namespace swarm::radio {

void LinkStatistics::recordInWindow(bool acked)
{
    if (m_windowCount == kWindow)
        m_windowAcked -= m_ackedWindow[m_windowNext] ? 1 : 0;
    else
        ++m_windowCount;
    m_ackedWindow[m_windowNext] = acked;
    m_windowAcked += acked ? 1 : 0;
    m_windowNext = (m_windowNext + 1) % kWindow;
}

void LinkStatistics::recordReply(bool acked, int retries, double roundTrip)
{
    recordInWindow(acked);
    if (!acked) {
        ++m_lost;
        ++m_consecutiveLost;
        return;
    }
    ++m_acked;
    m_consecutiveLost = 0;
    const auto quality = static_cast<std::uint8_t>((10 - std::clamp(retries, 0, 10)) * 10);
    if (m_qualityCount == kWindow)
        m_qualitySum -= m_quality[m_qualityNext];
    else
        ++m_qualityCount;
    m_quality[m_qualityNext] = quality;
    m_qualitySum += quality;
    m_qualityNext = (m_qualityNext + 1) % kWindow;
    // Averaging constant of about 20 exchanges: smooth enough for display, quick enough to show
    // a congested dongle within a fraction of a second at 100 Hz.
    constexpr double kSmoothing = 0.05;
    m_meanRoundTrip = m_acked == 1 ? roundTrip : m_meanRoundTrip + kSmoothing * (roundTrip - m_meanRoundTrip);
}

double LinkStatistics::linkQuality() const
{
    return m_qualityCount == 0 ? 100.0 : static_cast<double>(m_qualitySum) / static_cast<double>(m_qualityCount);
}

double LinkStatistics::ackRate() const
{
    return m_windowCount == 0 ? 1.0 : static_cast<double>(m_windowAcked) / static_cast<double>(m_windowCount);
}

} // namespace swarm::radio
