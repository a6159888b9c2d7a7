#include "radio/RadioUri.h"

#include <QByteArray>
#include <QStringList>

#include <algorithm>
#include <array>
#include <cassert>
#include <optional>

namespace swarm::radio {

namespace {

constexpr QLatin1String kScheme("radio://");
constexpr qsizetype kMaxParts = 4; // index, channel, rate, address
constexpr qsizetype kAddressHexDigits = 10;
constexpr qsizetype kMaxDecimalDigits = 9; // stays inside int

struct RateToken
{
    DataRate rate;
    const char *token;
};
constexpr std::array<RateToken, 3> kRateTokens{{
    {DataRate::Rate250K, "250K"},
    {DataRate::Rate1M, "1M"},
    {DataRate::Rate2M, "2M"},
}};

bool isAsciiDigit(QChar c)
{
    return c >= QLatin1Char('0') && c <= QLatin1Char('9');
}

bool isAsciiHexDigit(QChar c)
{
    return isAsciiDigit(c) || (c >= QLatin1Char('a') && c <= QLatin1Char('f'))
        || (c >= QLatin1Char('A') && c <= QLatin1Char('F'));
}

std::optional<int> parseDecimal(const QString &text)
{
    if (text.isEmpty() || text.size() > kMaxDecimalDigits || !std::all_of(text.begin(), text.end(), isAsciiDigit))
        return std::nullopt;
    return text.toInt();
}

class UriParser
{
public:
    explicit UriParser(const QString &uri) : m_uri(uri) {}

    Result<RadioUri> parse() const
    {
        if (!m_uri.startsWith(kScheme)) {
            const qsizetype schemeEnd = m_uri.indexOf(QStringLiteral("://"));
            if (schemeEnd < 0)
                return fail(QStringLiteral("has no scheme, expected radio://<index>/<channel>/<rate>/<address>"));
            return fail(QStringLiteral("scheme '%1' is unknown, expected radio://").arg(m_uri.left(schemeEnd)));
        }
        const QString rest = m_uri.mid(kScheme.size());
        const qsizetype query = rest.indexOf(QLatin1Char('?'));
        if (query >= 0)
            return fail(QStringLiteral("query '%1' is not supported").arg(rest.mid(query)));

        const QStringList parts = rest.split(QLatin1Char('/'));
        if (parts.size() > kMaxParts)
            return fail(QStringLiteral("has %1 parts after radio://, expected at most %2 "
                                       "(<index>/<channel>/<rate>/<address>)")
                            .arg(parts.size()).arg(kMaxParts));

        RadioUri result;
        const std::optional<int> index = parseDecimal(parts[0]);
        if (!index)
            return fail(QStringLiteral("dongle index '%1' is not a non-negative integer").arg(parts[0]));
        result.dongleIndex = *index;

        if (parts.size() > 1) {
            const std::optional<int> channel = parseDecimal(parts[1]);
            if (!channel)
                return fail(QStringLiteral("channel '%1' is not a non-negative integer").arg(parts[1]));
            if (*channel > kMaxChannel)
                return fail(QStringLiteral("channel %1 is out of range 0-%2").arg(*channel).arg(kMaxChannel));
            result.channel = *channel;
        }
        if (parts.size() > 2) {
            const auto token = std::find_if(kRateTokens.begin(), kRateTokens.end(),
                [&](const RateToken &t) { return parts[2] == QLatin1String(t.token); });
            if (token == kRateTokens.end())
                return fail(QStringLiteral("data rate '%1' is unknown, expected 250K, 1M or 2M").arg(parts[2]));
            result.rate = token->rate;
        }
        if (parts.size() > 3) {
            const QString &hex = parts[3];
            if (hex.isEmpty() || hex.size() > kAddressHexDigits || !std::all_of(hex.begin(), hex.end(), isAsciiHexDigit))
                return fail(QStringLiteral("address '%1' is not 1-%2 hex digits").arg(hex).arg(kAddressHexDigits));
            const QString padded = hex.rightJustified(kAddressHexDigits, QLatin1Char('0'));
            for (std::size_t i = 0; i < result.address.size(); ++i) {
                const auto at = static_cast<qsizetype>(2 * i);
                result.address[i] = static_cast<std::uint8_t>(QStringView(padded).mid(at, 2).toUInt(nullptr, 16));
            }
        }
        return result;
    }

private:
    Error fail(QString what) const
    {
        return makeError(QStringLiteral("radio URI '%1'").arg(m_uri), std::move(what));
    }

    const QString &m_uri;
};

} // namespace

QString RadioUri::toString() const
{
    const auto token = std::find_if(kRateTokens.begin(), kRateTokens.end(),
        [&](const RateToken &t) { return t.rate == rate; });
    assert(token != kRateTokens.end());
    const QByteArray hex =
        QByteArray(reinterpret_cast<const char *>(address.data()), static_cast<qsizetype>(address.size()))
            .toHex()
            .toUpper();
    return QStringLiteral("radio://%1/%2/%3/%4")
        .arg(dongleIndex)
        .arg(channel)
        .arg(QLatin1String(token->token), QString::fromLatin1(hex));
}

Result<RadioUri> RadioUri::parse(const QString &uri)
{
    return UriParser(uri).parse();
}

} // namespace swarm::radio
