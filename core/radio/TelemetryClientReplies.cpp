// Reply half of TelemetryClient: which downlink packet answers the pending request, which are
// late duplicates or strays, and what a misfit reply does (TelemetryClient.h).

#include "radio/TelemetryClient.h"

#include "radio/CrtpMessages.h"
#include "radio/CrtpWireIds.h"

namespace swarm::radio {

namespace {

using namespace crtp::detail;

constexpr std::uint8_t kExists = 17; // EEXIST (log.c)

// log.c answers control requests with an errno.
QString errnoText(std::uint8_t code)
{
    switch (code) {
    case 2:
        return QStringLiteral("2 (ENOENT: no such block or variable)");
    case 7:
        return QStringLiteral("7 (E2BIG: block larger than 26 bytes)");
    case 12:
        return QStringLiteral("12 (ENOMEM: no free block or variable slot)");
    case kExists:
        return QStringLiteral("17 (EEXIST: block already exists)");
    case 22:
        return QStringLiteral("22 (EINVAL: invalid log type)");
    default:
        return QString::number(code);
    }
}

} // namespace

void TelemetryClient::handleReply(const crtp::Packet &packet, double t)
{
    if (packet.port() != crtp::Port::Log)
        return;
    if (m_state == State::Idle || m_state == State::Failed) {
        ++m_ignored;
        return;
    }
    switch (packet.channel()) {
    case toc::kChannel:
        handleTocReply(packet);
        return;
    case logging::kControlChannel:
        handleControlReply(packet);
        return;
    case logging::kDataChannel:
        handleLogData(packet, t);
        return;
    default:
        reject(QStringLiteral("log packet on channel %1, which the log port does not use").arg(packet.channel()));
        return;
    }
}

void TelemetryClient::handleControlReply(const crtp::Packet &packet)
{
    const std::uint8_t expected = m_awaiting ? expectedCommand() : 0;
    const Result<crtp::DownlinkMessage> decoded = crtp::decodeDownlink(packet);
    if (!decoded) {
        if (expected != 0)
            fail(QStringLiteral("malformed reply (%1): expected %2").arg(decoded.error().toString(), expectedReply()));
        else
            reject(decoded.error().toString());
        return;
    }
    const auto &reply = std::get<crtp::LogControlReply>(decoded.value());
    if (reply.command != expected) {
        // A late duplicate of an earlier step's reply: without safelink the Crazyflie processes a
        // packet again when only its ack was lost, and answers twice.
        ++m_ignored;
        return;
    }
    if (m_state != State::ResettingLog && reply.blockId != m_settings.blockId) {
        reject(QStringLiteral("control reply to %1 for unknown block %2: this client's block is %3")
                   .arg(commandName(reply.command)).arg(reply.blockId).arg(m_settings.blockId));
        return;
    }
    // EEXIST to CREATE: the block is there from an earlier attempt whose reply was lost; cflib
    // (log.py) accepts it the same way.
    const bool exists = m_state == State::CreatingBlock && reply.errorCode == kExists;
    if (reply.errorCode != 0 && !exists) {
        fail(QStringLiteral("the Crazyflie refused %1 with error %2")
                 .arg(commandName(reply.command), errnoText(reply.errorCode)));
        return;
    }
    if (m_state == State::ResettingLog)
        advanceTo(State::FetchingTocInfo);
    else if (m_state == State::CreatingBlock)
        advanceTo(State::StartingBlock);
    else
        advanceTo(State::Streaming);
}

void TelemetryClient::handleTocReply(const crtp::Packet &packet)
{
    const bool pending = m_awaiting && (m_state == State::FetchingTocInfo || m_state == State::FetchingTocItems);
    const Result<crtp::DownlinkMessage> decoded = crtp::decodeDownlink(packet);
    if (!decoded) {
        if (pending)
            fail(QStringLiteral("malformed reply (%1): expected %2").arg(decoded.error().toString(), expectedReply()));
        else
            reject(decoded.error().toString());
        return;
    }
    if (const auto *info = std::get_if<crtp::TocInfoReply>(&decoded.value())) {
        if (!pending || m_state != State::FetchingTocInfo) {
            ++m_ignored; // duplicate
            return;
        }
        m_tocSize = info->count;
        m_tocCrc = info->crc;
        if (m_tocSize == 0) {
            fail(QStringLiteral("the log TOC is empty: expected pm.vbat and supervisor.info in it"));
            return;
        }
        m_nextItem = 0;
        m_tocItems.clear();
        m_cachedItems = 0;
        m_block = TelemetryBlock();
        if (const std::optional<CachedToc> cached = m_tocCache.lookup(m_tocCrc, m_tocSize); cached && useCachedToc(*cached))
            return;
        advanceTo(State::FetchingTocItems);
        return;
    }
    const auto &item = std::get<crtp::TocItemReply>(decoded.value());
    if (!pending || m_state != State::FetchingTocItems || item.id != m_nextItem) {
        ++m_ignored; // duplicate
        return;
    }
    handleTocItem(item);
}

void TelemetryClient::handleTocItem(const crtp::TocItemReply &item)
{
    if (const Status offered = m_block.offer(item); !offered) {
        fail(offered.error().toString());
        return;
    }
    if (m_tocCache.enabled())
        m_tocItems.push_back(item);
    m_awaiting = false;
    m_attempts = 0;
    ++m_nextItem;
    if (!m_block.complete() && m_nextItem < m_tocSize)
        return; // on to the next id
    if (const QString missing = m_block.missing(); !missing.isEmpty()) {
        fail(QStringLiteral("none of its %1 variables is %2").arg(m_tocSize).arg(missing), QStringLiteral("log TOC"));
        return;
    }
    storeToc();
    advanceTo(State::CreatingBlock);
}

void TelemetryClient::handleLogData(const crtp::Packet &packet, double t)
{
    if (m_state != State::StartingBlock && m_state != State::Streaming) {
        // Data of blocks a previous session left running, until the reset reaches the drone.
        ++m_ignored;
        return;
    }
    const Result<crtp::DownlinkMessage> decoded = crtp::decodeDownlink(packet);
    if (!decoded) {
        reject(decoded.error().toString());
        return;
    }
    const auto &data = std::get<crtp::LogData>(decoded.value());
    if (data.blockId != m_settings.blockId) {
        reject(QStringLiteral("log data for unknown block %1: this client's block is %2")
                   .arg(data.blockId).arg(m_settings.blockId));
        return;
    }
    if (data.size != m_block.valueBytes()) {
        reject(QStringLiteral("log data for block %1 has %2 value bytes: expected %3 (%4)")
                   .arg(data.blockId).arg(data.size).arg(m_block.valueBytes()).arg(m_block.layout()));
        return;
    }
    // Data of our block proves the start went through even when its reply was lost.
    if (m_state == State::StartingBlock)
        advanceTo(State::Streaming);

    m_block.decode(data.blockId, {data.values.data(), data.size}, m_telemetry);
    m_telemetry.onboardTimeMs = data.timestampMs;
    m_telemetry.lastUpdate = t;
    ++m_telemetry.updates;
    m_telemetry.valid = true;
}

} // namespace swarm::radio
