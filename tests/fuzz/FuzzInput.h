#pragma once

// The fuzzer's bytes read front to back: what a harness takes as choices, lengths and field values.
// Past the end every read gives zeros (or an empty span), so any input is a complete script.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

namespace swarm::fuzz {

class FuzzInput
{
public:
    FuzzInput(const std::uint8_t *data, std::size_t size) : m_bytes(data, size) {}

    bool empty() const { return m_bytes.empty(); }

    std::uint8_t byte()
    {
        if (m_bytes.empty())
            return 0;
        const std::uint8_t b = m_bytes.front();
        m_bytes = m_bytes.subspan(1);
        return b;
    }

    /// Up to n bytes, fewer at the end.
    std::span<const std::uint8_t> bytes(std::size_t n)
    {
        const std::span<const std::uint8_t> taken = m_bytes.first(std::min(n, m_bytes.size()));
        m_bytes = m_bytes.subspan(taken.size());
        return taken;
    }

    std::span<const std::uint8_t> rest() { return bytes(m_bytes.size()); }

private:
    std::span<const std::uint8_t> m_bytes;
};

} // namespace swarm::fuzz
