#pragma once

#include <cassert>
#include <cstddef>
#include <vector>

namespace swarm {

/// First-in first-out ring with a capacity fixed at construction: pushing never allocates, and a
/// full queue refuses the new element (the caller counts it). Not synchronised: the simulated
/// radio and mocap own theirs, CrazyradioLink guards its queues with the dongle's mutex.
template <typename T>
class BoundedQueue
{
public:
    explicit BoundedQueue(std::size_t capacity) : m_ring(capacity) { assert(capacity > 0); }

    bool push(const T &value)
    {
        if (m_size == m_ring.size())
            return false;
        m_ring[(m_head + m_size) % m_ring.size()] = value;
        ++m_size;
        return true;
    }
    const T &front() const
    {
        assert(m_size > 0);
        return m_ring[m_head];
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
    std::size_t capacity() const { return m_ring.size(); }

private:
    std::vector<T> m_ring;
    std::size_t m_head = 0;
    std::size_t m_size = 0;
};

} // namespace swarm
