#include "control/NeighbourGrid.h"

#include <QtGlobal>

#include <algorithm>
#include <cmath>

namespace swarm::control {

namespace {

std::size_t bucketCountFor(int capacity)
{
    std::size_t buckets = 1;
    while (buckets < 2 * static_cast<std::size_t>(std::max(capacity, 1)))
        buckets *= 2;
    return buckets;
}

} // namespace

NeighbourGrid::NeighbourGrid(int capacity)
    : m_points(static_cast<std::size_t>(std::max(capacity, 0))), m_cell(m_points.size()), m_order(m_points.size()),
      m_bucketStart(bucketCountFor(capacity) + 1), m_mask(bucketCountFor(capacity) - 1)
{}

std::size_t NeighbourGrid::bucketOf(const Cell &cell) const
{
    // The spatial hash of Teschner et al., "Optimized Spatial Hashing for Collision Detection of
    // Deformable Objects" (VMV 2003): three large primes, xor-combined.
    const auto mix = static_cast<std::uint64_t>(cell.x) * 73856093u ^ static_cast<std::uint64_t>(cell.y) * 19349663u
        ^ static_cast<std::uint64_t>(cell.z) * 83492791u;
    return static_cast<std::size_t>(mix) & m_mask;
}

void NeighbourGrid::build(std::span<const Eigen::Vector3d> points, double radius)
{
    Q_ASSERT(points.size() <= m_points.size());
    Q_ASSERT(std::isfinite(radius) && radius > 0.0);
    m_count = static_cast<int>(points.size());
    m_radius = radius;
    std::fill(m_bucketStart.begin(), m_bucketStart.end(), 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
        Q_ASSERT(points[i].allFinite());
        m_points[i] = points[i];
        // Cells beyond +-1e15 (10^15 radii away) merge; keeps the integer conversion defined.
        const Eigen::Vector3d scaled = (points[i] / radius).cwiseMax(-1e15).cwiseMin(1e15);
        m_cell[i] = {static_cast<std::int64_t>(std::floor(scaled.x())),
                     static_cast<std::int64_t>(std::floor(scaled.y())),
                     static_cast<std::int64_t>(std::floor(scaled.z()))};
        ++m_bucketStart[bucketOf(m_cell[i]) + 1];
    }
    for (std::size_t b = 1; b < m_bucketStart.size(); ++b)
        m_bucketStart[b] += m_bucketStart[b - 1];
    // Counting sort: each bucket's slots filled in point order, so the result is deterministic.
    // m_bucketStart[b] advances to the bucket's end and is moved back afterwards.
    for (std::size_t i = 0; i < points.size(); ++i)
        m_order[static_cast<std::size_t>(m_bucketStart[bucketOf(m_cell[i])]++)] = static_cast<int>(i);
    for (std::size_t b = m_bucketStart.size() - 1; b > 0; --b)
        m_bucketStart[b] = m_bucketStart[b - 1];
    m_bucketStart[0] = 0;
}

} // namespace swarm::control
