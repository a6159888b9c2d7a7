#include "scene/TrailBuffer.h"

#include <cassert>

namespace swarm::ui {

TrailBuffer::TrailBuffer(double span, std::size_t capacity)
    : m_ring(capacity), m_span(span), m_minInterval(span / static_cast<double>(capacity))
{
    assert(capacity > 0 && span > 0.0);
}

void TrailBuffer::append(double t, const Eigen::Vector3d &position)
{
    if (m_size > 0) {
        const double last = newest().t;
        if (t < last)
            clear();
        else if (t - last < m_minInterval)
            return;
    }
    dropBefore(t - m_span);
    if (m_size == m_ring.size()) { // full: overwrite the oldest
        m_oldest = (m_oldest + 1) % m_ring.size();
        --m_size;
    }
    m_ring[(m_oldest + m_size) % m_ring.size()] = Point{t, position};
    ++m_size;
}

void TrailBuffer::clear()
{
    m_oldest = 0;
    m_size = 0;
}

const TrailBuffer::Point &TrailBuffer::at(std::size_t i) const
{
    assert(i < m_size);
    return m_ring[(m_oldest + i) % m_ring.size()];
}

void TrailBuffer::dropBefore(double t)
{
    while (m_size > 0 && m_ring[m_oldest].t < t) {
        m_oldest = (m_oldest + 1) % m_ring.size();
        --m_size;
    }
}

} // namespace swarm::ui
