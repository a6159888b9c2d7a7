#pragma once

#include <atomic>
#include <cassert>
#include <cstddef>
#include <memory>
#include <new>
#include <optional>

namespace swarm::log {

/// Bounded multi-producer queue of fixed capacity (a power of two), lock-free: tryPush() never
/// waits, it fails when the queue is full. Dmitry Vyukov's bounded MPMC ring: each cell carries a
/// sequence number that tells producers and the consumer whose turn the cell is.
template <typename T>
class RecordQueue
{
public:
    explicit RecordQueue(std::size_t capacity) : m_mask(capacity - 1), m_cells(new Cell[capacity])
    {
        assert(capacity >= 2 && (capacity & (capacity - 1)) == 0);
        for (std::size_t i = 0; i < capacity; ++i)
            m_cells[i].sequence.store(i, std::memory_order_relaxed);
    }

    std::size_t capacity() const { return m_mask + 1; }

    /// Approximate number of queued items (exact when no push or pop is in progress).
    std::size_t size() const
    {
        const std::size_t head = m_dequeuePos.load(std::memory_order_relaxed);
        const std::size_t tail = m_enqueuePos.load(std::memory_order_relaxed);
        return tail >= head ? tail - head : 0;
    }

    bool tryPush(T &&value)
    {
        std::size_t pos = m_enqueuePos.load(std::memory_order_relaxed);
        for (;;) {
            Cell &cell = m_cells[pos & m_mask];
            const std::size_t seq = cell.sequence.load(std::memory_order_acquire);
            const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos);
            if (diff == 0) {
                if (m_enqueuePos.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) {
                    cell.value = std::move(value);
                    cell.sequence.store(pos + 1, std::memory_order_release);
                    return true;
                }
            } else if (diff < 0) {
                return false; // full
            } else {
                pos = m_enqueuePos.load(std::memory_order_relaxed);
            }
        }
    }

    std::optional<T> tryPop()
    {
        std::size_t pos = m_dequeuePos.load(std::memory_order_relaxed);
        for (;;) {
            Cell &cell = m_cells[pos & m_mask];
            const std::size_t seq = cell.sequence.load(std::memory_order_acquire);
            const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos + 1);
            if (diff == 0) {
                if (m_dequeuePos.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) {
                    std::optional<T> out(std::move(cell.value));
                    cell.sequence.store(pos + m_mask + 1, std::memory_order_release);
                    return out;
                }
            } else if (diff < 0) {
                return std::nullopt; // empty
            } else {
                pos = m_dequeuePos.load(std::memory_order_relaxed);
            }
        }
    }

private:
    struct Cell
    {
        std::atomic<std::size_t> sequence;
        T value;
    };

    const std::size_t m_mask;
    std::unique_ptr<Cell[]> m_cells;
    alignas(64) std::atomic<std::size_t> m_enqueuePos{0};
    alignas(64) std::atomic<std::size_t> m_dequeuePos{0};
};

} // namespace swarm::log
