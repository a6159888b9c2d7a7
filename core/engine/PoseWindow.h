#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <utility>

namespace swarm::engine {

/// The last poses of a drone at rest, in a fixed ring (no allocation on the control thread): how
/// far they wander from their mean tells whether the tracking is steady enough to fly on.
class PoseWindow
{
public:
    static constexpr std::size_t kCapacity = 128; ///< 1.28 s at 100 Hz

    void push(double t, const Eigen::Vector3d &position)
    {
        m_entries[m_next] = {t, position};
        m_next = (m_next + 1) % kCapacity;
        m_count = std::min(m_count + 1, kCapacity);
    }
    void clear() { m_count = 0; }

    /// Over the poses of the last `window` seconds before `now`: the largest distance from their
    /// mean [m], and the time they span [s] (0, 0 when empty).
    std::pair<double, double> spread(double now, double window) const
    {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        std::size_t n = 0;
        double oldest = now;
        forRecent(now, window, [&](double t, const Eigen::Vector3d &p) {
            sum += p;
            ++n;
            oldest = std::min(oldest, t);
        });
        if (n == 0)
            return {0.0, 0.0};
        const Eigen::Vector3d mean = sum / static_cast<double>(n);
        double largest = 0.0;
        forRecent(now, window, [&](double, const Eigen::Vector3d &p) { largest = std::max(largest, (p - mean).norm()); });
        return {largest, now - oldest};
    }

private:
    template <typename F>
    void forRecent(double now, double window, F f) const
    {
        for (std::size_t k = 0; k < m_count; ++k) {
            const auto &[t, p] = m_entries[(m_next + kCapacity - 1 - k) % kCapacity];
            if (now - t > window)
                break;
            f(t, p);
        }
    }

    std::array<std::pair<double, Eigen::Vector3d>, kCapacity> m_entries{};
    std::size_t m_next = 0, m_count = 0;
};

} // namespace swarm::engine
