#pragma once

// A bounds-checked little-endian reader over one NatNet datagram (NatNet SDK NatNetTypes.h: every
// multi-byte field is little-endian). Every read names its field; the first failure is kept
// (later reads return zero and do nothing), so a decoder reads a whole section and checks once.
// The Error names the message, the field and the byte offset from the start of the datagram.

#include "util/Result.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <type_traits>

namespace swarm::mocap::natnet {

class ByteReader
{
public:
    ByteReader(std::span<const std::uint8_t> bytes, const char *message) : m_bytes(bytes), m_message(message) {}

    std::size_t offset() const { return m_offset; }
    std::size_t remaining() const { return m_bytes.size() - m_offset; }
    bool failed() const { return m_error.has_value(); }
    const Error &error() const { return *m_error; }

    /// Records a failure at `at` unless one is already recorded.
    void fail(std::size_t at, const QString &field, const QString &what)
    {
        if (!m_error)
            m_error = makeError(QStringLiteral("%1 offset %2 (%3)").arg(QLatin1String(m_message)).arg(at).arg(field), what);
    }

    /// A trivially copyable little-endian value (the host is little-endian, asserted below).
    template <typename T>
    T read(const QString &field)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        T value{};
        if (!require(sizeof(T), field))
            return value;
        std::memcpy(&value, m_bytes.data() + m_offset, sizeof(T));
        m_offset += sizeof(T);
        return value;
    }

    void skip(std::size_t count, const QString &field)
    {
        if (require(count, field))
            m_offset += count;
    }

    /// A NUL-terminated string; the NUL must lie inside the datagram.
    QString readCString(const QString &field)
    {
        if (failed())
            return {};
        const std::uint8_t *begin = m_bytes.data() + m_offset;
        const void *nul = std::memchr(begin, 0, remaining());
        if (nul == nullptr) {
            fail(m_offset, field, QStringLiteral("string without its terminating NUL (%1 bytes left)").arg(remaining()));
            return {};
        }
        const auto length = static_cast<std::size_t>(static_cast<const std::uint8_t *>(nul) - begin);
        QString text = QString::fromUtf8(reinterpret_cast<const char *>(begin), static_cast<qsizetype>(length));
        m_offset += length + 1;
        return text;
    }

    /// An element count: >= 0, and count * minimumRecordSize bytes must remain (a misaligned parse
    /// reads counts like -1097420973, USC-ACTLab/libmotioncapture#6). Returns 0 on failure so loops
    /// do not run.
    int readCount(const QString &field, std::size_t minimumRecordSize)
    {
        const std::size_t at = m_offset;
        const auto count = read<std::int32_t>(field);
        if (failed())
            return 0;
        if (count < 0) {
            fail(at, field, QStringLiteral("negative count %1").arg(count));
            return 0;
        }
        const std::size_t needed = static_cast<std::size_t>(count) * minimumRecordSize;
        if (needed > remaining()) {
            fail(at, field, QStringLiteral("count %1 needs at least %2 bytes, %3 left").arg(count).arg(needed).arg(remaining()));
            return 0;
        }
        return count;
    }

private:
    static_assert(std::endian::native == std::endian::little, "NatNet decoding assumes a little-endian host");

    bool require(std::size_t count, const QString &field)
    {
        if (failed())
            return false;
        if (remaining() < count) {
            fail(m_offset, field, QStringLiteral("truncated: needs %1 bytes, %2 left").arg(count).arg(remaining()));
            return false;
        }
        return true;
    }

    std::span<const std::uint8_t> m_bytes;
    const char *m_message;
    std::size_t m_offset = 0;
    std::optional<Error> m_error;
};

} // namespace swarm::mocap::natnet
