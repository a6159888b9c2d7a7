#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace swarm::control {

/**
 * The pairs of points closer than a radius, in O(n + pairs found) per rebuild: a uniform grid of
 * cubic cells of the radius' size, hashed into 2^k >= 2 n buckets and counting-sorted, so a
 * point's neighbours are in the 27 cells around its own. Points of a different cell that share a
 * bucket (hash collisions) are told apart by their cell, so each pair is seen once.
 *
 * Allocation-free after construction; deterministic (the pairs come in the order of their first
 * point, then bucket order).
 */
class NeighbourGrid
{
public:
    /// Buffers for up to `capacity` points.
    explicit NeighbourGrid(int capacity);

    /// Sorts `points` into cells of side `radius` (> 0, finite) for forEachPair(). Preconditions
    /// (asserted): points.size() <= capacity, finite points.
    void build(std::span<const Eigen::Vector3d> points, double radius);

    /// Calls visit(i, j, distance) once for every pair i < j of the last build() closer than its
    /// radius (distance > 0; coincident points are skipped, they have no direction).
    template <typename Visit>
    void forEachPair(Visit &&visit) const
    {
        for (int i = 0; i < m_count; ++i) {
            const Cell &own = m_cell[static_cast<std::size_t>(i)];
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const Cell cell{own.x + dx, own.y + dy, own.z + dz};
                        const std::size_t bucket = bucketOf(cell);
                        for (int k = m_bucketStart[bucket]; k < m_bucketStart[bucket + 1]; ++k) {
                            const int j = m_order[static_cast<std::size_t>(k)];
                            if (j <= i || !(m_cell[static_cast<std::size_t>(j)] == cell))
                                continue;
                            const double distance =
                                (m_points[static_cast<std::size_t>(i)] - m_points[static_cast<std::size_t>(j)]).norm();
                            if (distance < m_radius && distance > 0.0)
                                visit(i, j, distance);
                        }
                    }
        }
    }

private:
    struct Cell
    {
        std::int64_t x = 0, y = 0, z = 0;
        bool operator==(const Cell &) const = default;
    };

    std::size_t bucketOf(const Cell &cell) const;

    std::vector<Eigen::Vector3d> m_points;
    std::vector<Cell> m_cell;
    std::vector<int> m_order;       ///< point indices sorted by bucket
    std::vector<int> m_bucketStart; ///< m_order[m_bucketStart[b] .. m_bucketStart[b + 1]) is bucket b
    std::size_t m_mask = 0;         ///< buckets - 1 (a power of two)
    double m_radius = 0.0;
    int m_count = 0;
};

} // namespace swarm::control
