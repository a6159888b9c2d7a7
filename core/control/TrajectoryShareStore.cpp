#include "control/TrajectoryShareStore.h"

#include <cassert>

namespace swarm::control {

namespace {

// splitmix64's finaliser (Steele, Lea & Flood, OOPSLA 2014): a bijective mix, so chaining it over
// the draw's coordinates gives independent-looking uniform bits for every (tick, sender, receiver).
std::uint64_t mix(std::uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

} // namespace

Result<TrajectoryShareStore> TrajectoryShareStore::create(int drones, int points,
                                                          const DecentralizedMpcSettings &settings)
{
    if (Status valid = settings.validate(); !valid)
        return valid.error();
    if (drones < 1 || drones > 1024)
        return makeError(QStringLiteral("TrajectoryShareStore.drones"),
                         QStringLiteral("expected 1-1024 drones, got %1").arg(drones));
    if (points < 1)
        return makeError(QStringLiteral("TrajectoryShareStore.points"),
                         QStringLiteral("expected at least one point per share, got %1").arg(points));
    return TrajectoryShareStore(drones, points, settings);
}

TrajectoryShareStore::TrajectoryShareStore(int drones, int points, const DecentralizedMpcSettings &settings)
    : m_drones(drones),
      m_delay(settings.shareDelay),
      m_loss(settings.shareLoss),
      m_seed(settings.shareLossSeed),
      m_depth(settings.shareDelay + 2 + kExtrapolatedTicks),
      m_ring(static_cast<std::size_t>(drones) * static_cast<std::size_t>(m_depth), PredictedTrajectory(points)),
      m_ringTick(m_ring.size(), -1),
      m_lastReceived(static_cast<std::size_t>(drones) * static_cast<std::size_t>(drones), -1)
{
}

void TrajectoryShareStore::reset(std::int64_t tick)
{
    m_firstTick = tick;
    std::fill(m_ringTick.begin(), m_ringTick.end(), -1);
    std::fill(m_lastReceived.begin(), m_lastReceived.end(), -1);
}

std::size_t TrajectoryShareStore::slot(int sender, std::int64_t tick) const
{
    return static_cast<std::size_t>(sender) * static_cast<std::size_t>(m_depth)
           + static_cast<std::size_t>(tick % m_depth);
}

PredictedTrajectory &TrajectoryShareStore::outbox(int sender, std::int64_t tick)
{
    assert(sender >= 0 && sender < m_drones && tick >= m_firstTick);
    const std::size_t s = slot(sender, tick);
    m_ringTick[s] = tick;
    return m_ring[s];
}

double TrajectoryShareStore::lossDraw(std::uint64_t seed, std::int64_t tick, int sender, int receiver)
{
    std::uint64_t h = mix(seed);
    h = mix(h ^ static_cast<std::uint64_t>(tick));
    h = mix(h ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(sender)));
    h = mix(h ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(receiver)));
    return static_cast<double>(h >> 11) * 0x1.0p-53; // the top 53 bits: uniform on [0, 1)
}

TrajectoryShareStore::Delivery TrajectoryShareStore::receive(int receiver, int sender, std::int64_t tick)
{
    assert(receiver >= 0 && receiver < m_drones && sender >= 0 && sender < m_drones && receiver != sender);
    Delivery delivery;
    std::int64_t &last = m_lastReceived[static_cast<std::size_t>(receiver) * static_cast<std::size_t>(m_drones)
                                        + static_cast<std::size_t>(sender)];
    const std::int64_t due = tick - 1 - m_delay;
    if (due >= m_firstTick && m_ringTick[slot(sender, due)] == due) {
        if (m_loss > 0.0 && lossDraw(m_seed, tick, sender, receiver) < m_loss) {
            delivery.lost = true;
        } else {
            delivery.delivered = true;
            last = due;
        }
    }
    // The age bound also keeps the slot read apart from the one its sender writes at this tick
    // (tick - last < m_depth).
    if (last >= m_firstTick && tick - last <= m_delay + 1 + kExtrapolatedTicks
        && m_ringTick[slot(sender, last)] == last)
        delivery.share = &m_ring[slot(sender, last)];
    return delivery;
}

} // namespace swarm::control
