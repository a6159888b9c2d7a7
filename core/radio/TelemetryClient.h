#pragma once

#include "radio/CrtpPacket.h"
#include "radio/TelemetryBlock.h"
#include "radio/TocCache.h"
#include "util/Result.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::radio {

struct TelemetrySettings
{
    std::uint16_t periodMs = 100; ///< log block period; > 0 (0 would be the firmware's one-shot)
    double timeout = 0.2;         ///< s without an answer before a request is sent again
    int retries = 3;              ///< resends per request before the client gives up
    std::uint8_t blockId = 1;     ///< log block id this client owns on the drone
    /// Folder of the log TOC cache (TocCache): a drone whose TOC CRC is there needs no
    /// GET_ITEM_V2 request. Empty: no cache, the TOC is downloaded on every connect. The engine
    /// passes TocCache::defaultDirectory(); tests pass a temporary folder.
    QString tocCacheDirectory;
};

/// The ground side of the Crazyflie log subsystem for one drone (firmware
/// docs/functional-areas/crtp/crtp_log.md, src/modules/src/log.c; cflib crazyflie/log.py, toc.py):
/// reset the drone's log blocks, read the log TOC (V2) until pm.vbat, supervisor.info and, if
/// present, pm.state are found, create one block with them, start it, then decode its LogData
/// packets into telemetry().
///
/// With settings.tocCacheDirectory set, the TOC info reply's CRC and count are looked up in the
/// TocCache first (as cflib's toc.py does): a hit takes the items from the file and goes straight
/// to CREATE_BLOCK_V2 without a single GET_ITEM_V2 request; a miss downloads the items and stores
/// them once the block has all it needs. A cache file that is invalid, or whose items do not give
/// the block its required variables, is ignored with a warning and replaced after the download:
/// the cache can make a connect faster, never fail it. A file write that fails is a warning too.
///
/// Non-blocking and driven by the engine tick: nextRequest() hands out at most one packet to send
/// to the drone, handleReply() takes every downlink packet of that drone (ack payloads; packets of
/// other ports are ignored). Replies ride on later acks, so the drone must keep receiving packets
/// (setpoints or null packets) for answers to come back. A request without an answer is sent again
/// after settings.timeout, settings.retries times, then the client is Failed with an Error naming
/// the drone, the step and what was expected. A reply that does not fit the pending request (bad
/// length, error code in a control reply) fails it too. A stray log packet (LogData of an unknown
/// block or of the wrong length, a reply nothing asked for) is counted and kept in lastError().
///
/// Each LogData value is checked before it is used (TelemetryBlock::decode): a NaN, infinite or
/// implausible pm.vbat, a supervisor.info that is no 16-bit integer, a pm.state outside its enum
/// leave their field "unknown", set its *Rejected flag and say why in telemetry().problem, and
/// count in telemetry().rejectedSamples (Telemetry documents what the engine does with them).
/// Such a sample is no stray packet: it does not touch lastError() or ignoredReplies().
///
/// Once streaming, neither call allocates, except to word the reason of a rejected value. Not
/// thread-safe: one caller (the engine thread).
class TelemetryClient
{
public:
    enum class State : std::uint8_t {
        Idle,             ///< nothing sent yet; the first nextRequest() starts
        ResettingLog,     ///< RESET: drop every block the drone may still stream
        FetchingTocInfo,  ///< TOC GET_INFO_V2
        FetchingTocItems, ///< TOC GET_ITEM_V2, one id after the other
        CreatingBlock,    ///< CREATE_BLOCK_V2
        StartingBlock,    ///< START (or START_BLOCK_V2 for periods that are not whole 10 ms)
        Streaming,        ///< LogData decoded into telemetry()
        Failed,           ///< gave up; lastError() says why; restart() tries again
    };

    explicit TelemetryClient(int drone, const TelemetrySettings &settings = TelemetrySettings{});

    /// The packet to send to the drone at time t [s], if any: the next step's request, or the
    /// pending one again after a timeout.
    std::optional<crtp::Packet> nextRequest(double t);
    /// One downlink packet from this drone, handled at time t [s].
    void handleReply(const crtp::Packet &packet, double t);
    /// Back to Idle, forgetting the TOC, the telemetry and the last error.
    void restart();

    int drone() const { return m_drone; }
    const TelemetrySettings &settings() const { return m_settings; }
    State state() const { return m_state; }
    bool isStreaming() const { return m_state == State::Streaming; }
    bool isFailed() const { return m_state == State::Failed; }
    const Telemetry &telemetry() const { return m_telemetry; }
    /// The latest problem: fatal when state() is Failed, otherwise a rejected stray packet.
    /// what is empty when there was none.
    const Error &lastError() const { return m_lastError; }
    /// Log packets that answered nothing pending: late duplicates of earlier replies (the drone
    /// processes a packet twice when only its ack was lost) and rejected strays.
    std::uint64_t ignoredReplies() const { return m_ignored; }
    /// Requests handed out, first attempts and resends.
    std::uint64_t requestsSent() const { return m_requestsSent; }
    /// The drone's log TOC: number of variables (0 before the TOC info reply) and CRC32.
    std::uint16_t tocSize() const { return m_tocSize; }
    std::uint32_t tocCrc() const { return m_tocCrc; }
    /// TOC items taken from the cache file on this connect (0: downloaded, or no cache).
    std::uint16_t cachedTocItems() const { return m_cachedItems; }
    const TelemetryBlock &block() const { return m_block; }

private:
    crtp::Packet buildRequest() const;
    std::uint8_t expectedCommand() const;
    static QString commandName(std::uint8_t command);
    QString stepName() const;
    QString expectedReply() const;
    void advanceTo(State state);
    void fail(const QString &what, const QString &step);
    void fail(const QString &what) { fail(what, stepName()); }
    void reject(const QString &what);

    void handleControlReply(const crtp::Packet &packet);
    void handleTocReply(const crtp::Packet &packet);
    void handleTocItem(const crtp::TocItemReply &item);
    bool useCachedToc(const CachedToc &cached);
    void storeToc();
    void handleLogData(const crtp::Packet &packet, double t);

    int m_drone;
    TelemetrySettings m_settings;
    State m_state = State::Idle;
    bool m_awaiting = false; ///< the current step's request is out, no answer yet
    double m_sentAt = 0.0;
    int m_attempts = 0;      ///< of the current request
    std::uint16_t m_tocSize = 0;
    std::uint32_t m_tocCrc = 0;
    std::uint16_t m_nextItem = 0;
    TocCache m_tocCache;
    std::vector<crtp::TocItemReply> m_tocItems; ///< fetched so far, for the cache; freed once stored
    std::uint16_t m_cachedItems = 0;
    TelemetryBlock m_block;
    Telemetry m_telemetry;
    Error m_lastError;
    std::uint64_t m_ignored = 0;
    std::uint64_t m_requestsSent = 0;
};

/// "Idle", "FetchingTocItems", ... Beware in tests: QCOMPARE on a State finds this by
/// argument-dependent lookup and delete[]s the literal when the comparison fails; compare the
/// names instead.
const char *toString(TelemetryClient::State state);

} // namespace swarm::radio
