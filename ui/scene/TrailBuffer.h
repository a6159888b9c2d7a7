#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace swarm::ui {

/// Where a drone was over the last `span` seconds, for its trail in the scene: a fixed-size ring
/// (no allocation after construction, however long the flight), oldest first.
///
/// Points closer in time than span / capacity are skipped, so the trail covers the whole span
/// whatever rate the snapshots arrive at (30 Hz from the main window, faster in tests). Time
/// running backwards means a new run: the trail starts again.
class TrailBuffer
{
public:
    struct Point
    {
        double t = 0.0;
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
    };

    explicit TrailBuffer(double span = 10.0, std::size_t capacity = 600);

    void append(double t, const Eigen::Vector3d &position);
    void clear();

    std::size_t size() const { return m_size; }
    std::size_t capacity() const { return m_ring.size(); }
    double span() const { return m_span; }
    bool empty() const { return m_size == 0; }
    /// i = 0 is the oldest point kept.
    const Point &at(std::size_t i) const;
    const Point &newest() const { return at(m_size - 1); }

private:
    void dropBefore(double t);

    std::vector<Point> m_ring;
    std::size_t m_oldest = 0;
    std::size_t m_size = 0;
    double m_span;
    double m_minInterval;
};

} // namespace swarm::ui
