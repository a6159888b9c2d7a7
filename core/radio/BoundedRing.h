#pragma once

#include <cassert>
#include <cstddef>
#include <vector>

namespace swarm::radio {

/// First-in first-out ring of fixed capacity: push never allocates and refuses when full (the
/// caller counts it). Not synchronised; CrazyradioLink guards its rings with the dongle's mutex.
/// (sim::BoundedQueue is the same idea, but core/radio cannot depend on core/sim.)
template <typename T>
class BoundedRing
{
public:
    explicit BoundedRing(std::size_t capacity) : m_ring(capacity) { assert(capacity > 0); }

    bool push(const T &value)
    {
        if (m_size == m_ring.size())
            return false;
        m_ring[(m_head + m_size) % m_ring.size()] = value;
        ++m_size;
        return true;
    }
    T pop()
    {
        assert(m_size > 0);
        T value = m_ring[m_head];
        m_head = (m_head + 1) % m_ring.size();
        --m_size;
        return value;
    }
    void clear()
    {
        m_head = 0;
        m_size = 0;
    }
    bool empty() const { return m_size == 0; }
    std::size_t size() const { return m_size; }

private:
    std::vector<T> m_ring;
    std::size_t m_head = 0;
    std::size_t m_size = 0;
};

} // namespace swarm::radio
