#include "radio/TelemetryClient.h"

#include "radio/CrtpMessages.h"
#include "radio/CrtpWireIds.h"
#include "radio/TelemetryLogging.h"

#include <QLoggingCategory>

#include <algorithm>
#include <array>
#include <cassert>

namespace swarm::radio {

namespace {

using namespace crtp::detail;

// The legacy START (period in 10 ms units, u8) works on every firmware; START_BLOCK_V2 (period in
// ms, u16) only on firmware 2024.10+ (firmware log.c, crtp_log.md). So use the legacy form whenever
// it can say the period.
bool useLegacyStart(std::uint16_t periodMs)
{
    return periodMs % logging::kLegacyPeriodUnitMs == 0 && periodMs <= 255 * logging::kLegacyPeriodUnitMs;
}

} // namespace

TelemetryClient::TelemetryClient(int drone, const TelemetrySettings &settings)
    : m_drone(drone), m_settings(settings), m_tocCache(settings.tocCacheDirectory)
{
    assert(drone >= 0);
    assert(settings.periodMs > 0 && settings.timeout > 0.0 && settings.retries >= 0);
}

void TelemetryClient::restart()
{
    *this = TelemetryClient(m_drone, m_settings);
}

std::optional<crtp::Packet> TelemetryClient::nextRequest(double t)
{
    if (m_state == State::Streaming || m_state == State::Failed)
        return std::nullopt;
    if (m_state == State::Idle)
        advanceTo(State::ResettingLog);
    if (m_awaiting) {
        if (t - m_sentAt + 1e-9 < m_settings.timeout)
            return std::nullopt;
        if (m_attempts > m_settings.retries) {
            fail(QStringLiteral("no answer to %1 sent %2 s apart: expected %3")
                     .arg(m_attempts == 1 ? QStringLiteral("1 request") : QStringLiteral("%1 requests").arg(m_attempts))
                     .arg(m_settings.timeout).arg(expectedReply()));
            return std::nullopt;
        }
    }
    m_awaiting = true;
    m_sentAt = t;
    ++m_attempts;
    ++m_requestsSent;
    return buildRequest();
}

crtp::Packet TelemetryClient::buildRequest() const
{
    switch (m_state) {
    case State::ResettingLog:
        return crtp::encode(crtp::UplinkMessage{crtp::LogReset{}});
    case State::FetchingTocInfo:
        return crtp::encode(crtp::UplinkMessage{crtp::TocInfoRequest{crtp::Port::Log}});
    case State::FetchingTocItems:
        return crtp::encode(crtp::UplinkMessage{crtp::TocItemRequest{crtp::Port::Log, m_nextItem}});
    case State::CreatingBlock:
        return crtp::encode(crtp::UplinkMessage{m_block.createRequest(m_settings.blockId)});
    case State::StartingBlock:
        return crtp::encode(crtp::UplinkMessage{
            crtp::LogStartBlock{m_settings.blockId, m_settings.periodMs, useLegacyStart(m_settings.periodMs)}});
    case State::Idle:
    case State::Streaming:
    case State::Failed:
        break;
    }
    assert(false && "no request in this state");
    return crtp::Packet();
}

std::uint8_t TelemetryClient::expectedCommand() const
{
    switch (m_state) {
    case State::ResettingLog:
        return logging::kReset;
    case State::CreatingBlock:
        return logging::kCreateBlockV2;
    case State::StartingBlock:
        return useLegacyStart(m_settings.periodMs) ? logging::kStartBlock : logging::kStartBlockV2;
    default:
        return 0;
    }
}

QString TelemetryClient::commandName(std::uint8_t command)
{
    switch (command) {
    case logging::kReset:
        return QStringLiteral("RESET (0x05)");
    case logging::kCreateBlockV2:
        return QStringLiteral("CREATE_BLOCK_V2 (0x06)");
    case logging::kStartBlock:
        return QStringLiteral("START (0x03)");
    case logging::kStartBlockV2:
        return QStringLiteral("START_BLOCK_V2 (0x08)");
    default:
        return QStringLiteral("command 0x%1").arg(command, 2, 16, QLatin1Char('0'));
    }
}

QString TelemetryClient::stepName() const
{
    switch (m_state) {
    case State::Idle:
        return QStringLiteral("idle");
    case State::ResettingLog:
        return QStringLiteral("log reset");
    case State::FetchingTocInfo:
        return QStringLiteral("log TOC info");
    case State::FetchingTocItems:
        return QStringLiteral("log TOC item %1 of %2").arg(m_nextItem).arg(m_tocSize);
    case State::CreatingBlock:
        return QStringLiteral("log block %1 create").arg(m_settings.blockId);
    case State::StartingBlock:
        return QStringLiteral("log block %1 start").arg(m_settings.blockId);
    case State::Streaming:
        return QStringLiteral("log data");
    case State::Failed:
        break;
    }
    return QStringLiteral("failed");
}

QString TelemetryClient::expectedReply() const
{
    switch (m_state) {
    case State::FetchingTocInfo:
        return QStringLiteral("a log TOC GET_INFO_V2 reply (port 5 channel 0)");
    case State::FetchingTocItems:
        return QStringLiteral("a log TOC GET_ITEM_V2 reply for id %1 (port 5 channel 0)").arg(m_nextItem);
    case State::ResettingLog:
    case State::CreatingBlock:
    case State::StartingBlock:
        return QStringLiteral("a log control reply (port 5 channel 1) to %1%2")
            .arg(commandName(expectedCommand()),
                m_state == State::ResettingLog ? QString() : QStringLiteral(" for block %1").arg(m_settings.blockId));
    default:
        return QStringLiteral("nothing");
    }
}

bool TelemetryClient::useCachedToc(const CachedToc &cached)
{
    // The file passed TocCache's checks; whether its items make this block is the block's
    // question, asked as for downloaded items. A file that fails it is treated like a corrupt one
    // (download, then replace): the cache must never make a connect fail that a download passes.
    TelemetryBlock block;
    for (const crtp::TocItemReply &item : cached.items) {
        if (const Status offered = block.offer(item); !offered) {
            qCWarning(lcTelemetry, "drone %d: log TOC cache: ignoring %s: %s; the TOC is downloaded", m_drone,
                qPrintable(m_tocCache.fileFor(cached.crc)), qPrintable(offered.error().toString()));
            return false;
        }
    }
    const bool more = !block.complete() && !cached.complete();
    if (!more && !block.missing().isEmpty()) {
        qCWarning(lcTelemetry, "drone %d: log TOC cache: ignoring %s: all %u items cached and none is %s; the TOC is downloaded",
            m_drone, qPrintable(m_tocCache.fileFor(cached.crc)), unsigned{cached.count}, qPrintable(block.missing()));
        return false;
    }
    m_block = block;
    m_tocItems = cached.items;
    m_cachedItems = static_cast<std::uint16_t>(cached.items.size());
    m_nextItem = m_cachedItems;
    if (more) {
        // A prefix that lacks a variable the block wants (written by a client that wanted less):
        // fetch the rest as a download would, and store the longer prefix.
        advanceTo(State::FetchingTocItems);
        return true;
    }
    m_tocItems = {};
    advanceTo(State::CreatingBlock);
    return true;
}

void TelemetryClient::storeToc()
{
    // The drones of a swarm connect at once, so on a cold cache each downloads the same TOC: the
    // first one to finish writes it, the others find the same items there and leave it (QSaveFile
    // syncs the file to disk, a read is cheaper). Same items, not just a valid file: a file the
    // block could not use is valid too, and must be replaced.
    const auto alreadyThere = [this] {
        const Result<CachedToc> there = m_tocCache.read(m_tocCrc, m_tocSize);
        return there.ok() && there->items.size() >= m_tocItems.size()
            && std::equal(m_tocItems.begin(), m_tocItems.end(), there->items.begin());
    };
    if (m_tocCache.enabled() && m_tocItems.size() > m_cachedItems && !alreadyThere()) {
        CachedToc toc;
        toc.crc = m_tocCrc;
        toc.count = m_tocSize;
        toc.items = std::move(m_tocItems);
        if (const Status stored = m_tocCache.store(toc); !stored)
            qCWarning(lcTelemetry, "drone %d: log TOC cache: %s", m_drone, qPrintable(stored.error().toString()));
    }
    m_tocItems = {}; // not needed while streaming
}

void TelemetryClient::advanceTo(State state)
{
    m_state = state;
    m_awaiting = false;
    m_attempts = 0;
    if (state == State::Streaming)
        qCInfo(lcTelemetry, "drone %d: telemetry block %u streams every %u ms (%s; %u of its TOC items from the cache)",
            m_drone, unsigned{m_settings.blockId}, unsigned{m_settings.periodMs}, qPrintable(m_block.layout()),
            unsigned{m_cachedItems});
}

void TelemetryClient::fail(const QString &what, const QString &step)
{
    m_lastError = makeError(QStringLiteral("drone %1, %2").arg(m_drone).arg(step), what);
    m_state = State::Failed;
    m_awaiting = false;
    qCWarning(lcTelemetry, "%s", qPrintable(m_lastError.toString()));
}

void TelemetryClient::reject(const QString &what)
{
    m_lastError = makeError(QStringLiteral("drone %1, %2").arg(m_drone).arg(stepName()), what);
    ++m_ignored;
}

const char *toString(TelemetryClient::State state)
{
    constexpr std::array<const char *, 8> kNames{"Idle", "ResettingLog", "FetchingTocInfo", "FetchingTocItems",
        "CreatingBlock", "StartingBlock", "Streaming", "Failed"};
    const auto index = static_cast<std::size_t>(state);
    return index < kNames.size() ? kNames[index] : "?";
}

} // namespace swarm::radio
