#pragma once

#include "radio/CrtpMessages.h"
#include "util/Result.h"

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::radio {

/// What a TocCache file holds for one log TOC: its CRC and item count as GET_INFO_V2 gave them and
/// the items fetched with GET_ITEM_V2, ids 0..items.size()-1 in order. A client stops fetching once
/// it has every variable it needs, so the items may be a prefix of the TOC (complete() says).
struct CachedToc
{
    std::uint32_t crc = 0;
    std::uint16_t count = 0;
    std::vector<crtp::TocItemReply> items; ///< port Log, items[i].id == i

    bool complete() const { return items.size() == count; }
};

/// Log TOCs on disk keyed by their CRC, so that a drone whose firmware was seen before needs no
/// GET_ITEM_V2 request on connect. The same scheme as cflib (crazyflie-lib-python
/// cflib/crazyflie/toccache.py: one JSON file per CRC named "%08X.json" in a writable cache
/// folder, looked up after the TOC info reply in toc.py): the firmware's CRC chains the type,
/// group and name of every TOC entry (crazyflie-firmware src/modules/src/log.c, logInit), so an
/// equal CRC means an equal TOC.
///
/// One file per CRC, `<directory>/<CRC as 8 upper-case hex digits>.json`:
///
///     {"format": "swarmstation-log-toc", "version": 1, "toc_protocol": 2,
///      "crc": "8F1A22C3", "count": 12,
///      "items": [{"id": 0, "type": 7, "group": "pm", "name": "vbat"}, ...]}
///
/// A file is never trusted blindly: read() validates every field (format, version, the V2 TOC
/// protocol, the CRC against the file name and the drone's, the count against the drone's, ids
/// 0..n-1 in order, each type a byte, each group and name a non-empty printable ASCII string that
/// fits a GET_ITEM_V2 reply, no name twice), and any failure makes the file a miss. Writes are
/// atomic (QSaveFile): a crash mid-write leaves the old file or none, never half of one.
///
/// Holds only the directory: cheap to copy, no state between calls. An empty directory disables
/// the cache (every lookup misses, store() does nothing).
class TocCache
{
public:
    /// The file format this code writes and reads.
    static constexpr int kFormatVersion = 1;

    explicit TocCache(QString directory = QString());

    bool enabled() const { return !m_directory.isEmpty(); }
    const QString &directory() const { return m_directory; }
    /// `<directory>/<CRC as %08X>.json`; empty when disabled.
    QString fileFor(std::uint32_t crc) const;

    /// The file for crc, validated against the drone's crc and count. Error.where names the file
    /// and the field ("…/8F1A22C3.json: items[3].name"); what says what was expected. A missing
    /// file is an Error too (what: "no such file"); lookup() tells the two apart.
    Result<CachedToc> read(std::uint32_t crc, std::uint16_t count) const;
    /// read() for a client: the cached TOC, or nullopt on a miss. A file that exists but fails
    /// validation is a miss with a warning (swarm.radio.toc) and is replaced by the next store().
    std::optional<CachedToc> lookup(std::uint32_t crc, std::uint16_t count) const;
    /// Writes toc to fileFor(toc.crc), atomically, creating the directory. Error names the file.
    Status store(const CachedToc &toc) const;

    /// The per-user default: $SWARMSTATION_TOC_CACHE when set ("off" disables the cache),
    /// otherwise QStandardPaths::GenericCacheLocation + "/swarmstation/toc" (~/.cache/swarmstation/toc;
    /// $XDG_CACHE_HOME moves it), shared by the GUI and the CLI.
    static QString defaultDirectory();

private:
    QString m_directory;
};

} // namespace swarm::radio
