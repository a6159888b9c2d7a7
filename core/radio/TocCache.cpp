#include "radio/TocCache.h"

#include "radio/TelemetryLogging.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QLoggingCategory>
#include <QSaveFile>
#include <QSet>
#include <QStandardPaths>

#include <cassert>
#include <cmath>

namespace swarm::radio {

namespace {

const QString kFormat = QStringLiteral("swarmstation-log-toc");
// The TOC commands the items came from: GET_INFO_V2 / GET_ITEM_V2 (ids u16; log.c). A TOC read
// with the V1 commands (ids u8) would be another protocol, not this file's.
constexpr int kTocProtocol = 2;
// A V2 TOC has at most 65535 items of at most ~90 bytes of JSON each: anything larger is no
// file this code wrote, and reading it whole would only waste memory.
constexpr qint64 kMaxFileBytes = 8 * 1024 * 1024;
// log.c (logInit) asserts strlen(name) + strlen(group) + 2 <= 26 for every variable, so that its
// GET_ITEM_V2 reply fits a CRTP packet; a longer pair is no Crazyflie's.
constexpr qsizetype kMaxNameBytes = 24;

QString crcText(std::uint32_t crc)
{
    return QStringLiteral("%1").arg(crc, 8, 16, QLatin1Char('0')).toUpper();
}

/// A JSON number that is a whole number in lo..hi (JSON numbers are doubles: 1.5 or 1e300 is none).
std::optional<qint64> wholeNumber(const QJsonValue &value, qint64 lo, qint64 hi)
{
    if (!value.isDouble())
        return std::nullopt;
    const double v = value.toDouble();
    if (!std::isfinite(v) || std::trunc(v) != v || v < static_cast<double>(lo) || v > static_cast<double>(hi))
        return std::nullopt;
    return static_cast<qint64>(v);
}

/// A TOC group or name as the firmware spells them: printable ASCII, not empty.
bool isTocName(const QJsonValue &value)
{
    if (!value.isString())
        return false;
    const QString s = value.toString();
    if (s.isEmpty())
        return false;
    for (const QChar c : s) {
        if (c.unicode() < 0x20 || c.unicode() > 0x7E)
            return false;
    }
    return true;
}

} // namespace

TocCache::TocCache(QString directory) : m_directory(std::move(directory)) {}

QString TocCache::fileFor(std::uint32_t crc) const
{
    if (!enabled())
        return QString();
    return QDir(m_directory).filePath(crcText(crc) + QStringLiteral(".json"));
}

Result<CachedToc> TocCache::read(std::uint32_t crc, std::uint16_t count) const
{
    const QString path = fileFor(crc);
    if (path.isEmpty())
        return makeError(QStringLiteral("log TOC cache"), QStringLiteral("disabled (no directory)"));
    const auto bad = [&path](const QString &field, const QString &what) {
        return makeError(field.isEmpty() ? path : path + QStringLiteral(": ") + field, what);
    };
    QFile file(path);
    if (!file.exists())
        return bad(QString(), QStringLiteral("no such file"));
    if (!file.open(QIODevice::ReadOnly))
        return bad(QString(), QStringLiteral("cannot be read: %1").arg(file.errorString()));
    if (file.size() > kMaxFileBytes)
        return bad(QString(), QStringLiteral("%1 bytes: expected at most %2").arg(file.size()).arg(kMaxFileBytes));
    QJsonParseError parse{};
    const QJsonDocument document = QJsonDocument::fromJson(file.readAll(), &parse);
    if (parse.error != QJsonParseError::NoError)
        return bad(QString(), QStringLiteral("not JSON (%1 at byte %2)").arg(parse.errorString()).arg(parse.offset));
    if (!document.isObject())
        return bad(QString(), QStringLiteral("expected a JSON object"));
    const QJsonObject root = document.object();

    if (root.value(QStringLiteral("format")) != QJsonValue(kFormat))
        return bad(QStringLiteral("format"), QStringLiteral("expected \"%1\"").arg(kFormat));
    if (wholeNumber(root.value(QStringLiteral("version")), kFormatVersion, kFormatVersion) != kFormatVersion)
        return bad(QStringLiteral("version"), QStringLiteral("expected %1").arg(kFormatVersion));
    if (wholeNumber(root.value(QStringLiteral("toc_protocol")), kTocProtocol, kTocProtocol) != kTocProtocol)
        return bad(QStringLiteral("toc_protocol"), QStringLiteral("expected %1 (GET_INFO_V2/GET_ITEM_V2)").arg(kTocProtocol));
    // The name says which CRC the file is for; the content must say the same, or it was copied or
    // renamed and describes another TOC.
    if (root.value(QStringLiteral("crc")) != QJsonValue(crcText(crc)))
        return bad(QStringLiteral("crc"), QStringLiteral("expected \"%1\" (the drone's TOC CRC)").arg(crcText(crc)));
    const std::optional<qint64> storedCount = wholeNumber(root.value(QStringLiteral("count")), 1, 0xFFFF);
    if (!storedCount)
        return bad(QStringLiteral("count"), QStringLiteral("expected a whole number 1..65535"));
    if (*storedCount != count)
        return bad(QStringLiteral("count"),
            QStringLiteral("%1 items: the drone's TOC with this CRC has %2").arg(*storedCount).arg(count));
    const QJsonValue itemsValue = root.value(QStringLiteral("items"));
    if (!itemsValue.isArray())
        return bad(QStringLiteral("items"), QStringLiteral("expected an array"));
    const QJsonArray items = itemsValue.toArray();
    if (items.isEmpty() || items.size() > count)
        return bad(QStringLiteral("items"), QStringLiteral("%1 entries: expected 1..%2 (the count)").arg(items.size()).arg(count));

    CachedToc toc;
    toc.crc = crc;
    toc.count = count;
    toc.items.reserve(static_cast<std::size_t>(items.size()));
    QSet<QString> names;
    for (qsizetype i = 0; i < items.size(); ++i) {
        const QString at = QStringLiteral("items[%1]").arg(i);
        if (!items.at(i).isObject())
            return bad(at, QStringLiteral("expected an object"));
        const QJsonObject item = items.at(i).toObject();
        // Ids in order without a gap: the client offers item k as the reply to GET_ITEM_V2 k.
        if (wholeNumber(item.value(QStringLiteral("id")), i, i) != i)
            return bad(at + QStringLiteral(".id"), QStringLiteral("expected %1").arg(i));
        // The type byte is kept as the drone sent it; whether it is a log.h type is the block's
        // question (TelemetryBlock::offer), as for a downloaded item.
        const std::optional<qint64> type = wholeNumber(item.value(QStringLiteral("type")), 0, 255);
        if (!type)
            return bad(at + QStringLiteral(".type"), QStringLiteral("expected a whole number 0..255"));
        const QJsonValue group = item.value(QStringLiteral("group"));
        if (!isTocName(group))
            return bad(at + QStringLiteral(".group"), QStringLiteral("expected a non-empty printable ASCII string"));
        const QJsonValue name = item.value(QStringLiteral("name"));
        if (!isTocName(name))
            return bad(at + QStringLiteral(".name"), QStringLiteral("expected a non-empty printable ASCII string"));
        const QString g = group.toString(), n = name.toString();
        if (g.size() + n.size() > kMaxNameBytes)
            return bad(at, QStringLiteral("%1.%2 is longer than a log TOC entry can be (%3 characters together)")
                               .arg(g, n).arg(kMaxNameBytes));
        const QString full = g + QLatin1Char('.') + n;
        if (names.contains(full))
            return bad(at, QStringLiteral("%1 appears twice").arg(full));
        names.insert(full);
        toc.items.push_back(crtp::TocItemReply{crtp::Port::Log, static_cast<std::uint16_t>(i),
            static_cast<std::uint8_t>(*type), g.toStdString(), n.toStdString()});
    }
    return toc;
}

std::optional<CachedToc> TocCache::lookup(std::uint32_t crc, std::uint16_t count) const
{
    if (!enabled() || !QFileInfo::exists(fileFor(crc)))
        return std::nullopt;
    Result<CachedToc> cached = read(crc, count);
    if (!cached) {
        qCWarning(lcTocCache, "log TOC cache: ignoring %s; the TOC is downloaded and the file replaced",
            qPrintable(cached.error().toString()));
        return std::nullopt;
    }
    return std::move(cached).value();
}

Status TocCache::store(const CachedToc &toc) const
{
    if (!enabled())
        return Done{};
    assert(!toc.items.empty() && toc.items.size() <= toc.count);
    const QString path = fileFor(toc.crc);
    if (!QDir().mkpath(m_directory))
        return makeError(m_directory, QStringLiteral("cannot create the log TOC cache folder"));
    QJsonArray items;
    for (const crtp::TocItemReply &item : toc.items) {
        QJsonObject o;
        o[QStringLiteral("id")] = item.id;
        o[QStringLiteral("type")] = item.type;
        o[QStringLiteral("group")] = QString::fromStdString(item.group);
        o[QStringLiteral("name")] = QString::fromStdString(item.name);
        items.append(o);
    }
    QJsonObject root;
    root[QStringLiteral("format")] = kFormat;
    root[QStringLiteral("version")] = kFormatVersion;
    root[QStringLiteral("toc_protocol")] = kTocProtocol;
    root[QStringLiteral("crc")] = crcText(toc.crc);
    root[QStringLiteral("count")] = toc.count;
    root[QStringLiteral("items")] = items;

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(path, QStringLiteral("cannot be written: %1").arg(file.errorString()));
    file.write(QJsonDocument(root).toJson(QJsonDocument::Indented));
    if (!file.commit())
        return makeError(path, QStringLiteral("cannot be written: %1").arg(file.errorString()));
    return Done{};
}

QString TocCache::defaultDirectory()
{
    const QString chosen = qEnvironmentVariable("SWARMSTATION_TOC_CACHE");
    if (chosen == QLatin1String("off"))
        return QString();
    if (!chosen.isEmpty())
        return chosen;
    const QString base = QStandardPaths::writableLocation(QStandardPaths::GenericCacheLocation);
    return base.isEmpty() ? QString() : base + QStringLiteral("/swarmstation/toc");
}

} // namespace swarm::radio
