#include "report/RunParameters.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <functional>

namespace swarm::report {

namespace {

QString normalised(const QString &key)
{
    QString out;
    for (QChar c : key) {
        if (c.isLetterOrNumber())
            out += c.toLower();
    }
    return out;
}

QStringList normalised(const QStringList &keys)
{
    QStringList out;
    for (const QString &k : keys)
        out << normalised(k);
    return out;
}

/// Depth-first search of the first key (in document order) whose normalised name is in
/// `keys` and whose value `accept` takes.
template <typename T>
std::optional<FoundParameter<T>> find(const QJsonObject &object, const QStringList &keys,
                                      const std::function<std::optional<T>(const QJsonValue &)> &accept,
                                      const QString &prefix = {})
{
    const QStringList wanted = normalised(keys);
    for (auto it = object.begin(); it != object.end(); ++it) {
        const QString path = prefix.isEmpty() ? it.key() : prefix + QLatin1Char('.') + it.key();
        if (wanted.contains(normalised(it.key()))) {
            if (auto value = accept(it.value()))
                return FoundParameter<T>{*value, path};
        }
    }
    for (auto it = object.begin(); it != object.end(); ++it) {
        if (it.value().isObject()) {
            const QString path = prefix.isEmpty() ? it.key() : prefix + QLatin1Char('.') + it.key();
            if (auto found = find<T>(it.value().toObject(), keys, accept, path))
                return found;
        }
    }
    return std::nullopt;
}

std::optional<double> number(const QJsonValue &v)
{
    if (v.isDouble())
        return v.toDouble();
    if (v.isString()) {
        bool ok = false;
        const double d = v.toString().trimmed().toDouble(&ok);
        if (ok)
            return d;
    }
    return std::nullopt;
}

std::optional<double> numberIn(const QJsonValue &v, double lower, double upper)
{
    const auto d = number(v);
    if (d && *d > lower && *d <= upper)
        return d;
    return std::nullopt;
}

std::optional<bool> flag(const QJsonValue &v)
{
    if (v.isBool())
        return v.toBool();
    if (v.isDouble())
        return v.toDouble() != 0.0;
    if (v.isString()) {
        const QString s = normalised(v.toString());
        static const QStringList yes = {QStringLiteral("true"), QStringLiteral("on"), QStringLiteral("yes"),
                                        QStringLiteral("with"), QStringLiteral("enabled"), QStringLiteral("1")};
        static const QStringList no = {QStringLiteral("false"), QStringLiteral("off"), QStringLiteral("no"),
                                       QStringLiteral("without"), QStringLiteral("disabled"), QStringLiteral("none"),
                                       QStringLiteral("0")};
        if (yes.contains(s))
            return true;
        if (no.contains(s))
            return false;
    }
    return std::nullopt;
}

} // namespace

QStringList RunParameters::collisionRadiusKeys()
{
    return {QStringLiteral("collision_radius_m"), QStringLiteral("collision_radius"), QStringLiteral("R_r"),
            QStringLiteral("R_r_m"), QStringLiteral("safety_radius_m"), QStringLiteral("safety_radius")};
}

QStringList RunParameters::speedReferenceKeys()
{
    return {QStringLiteral("speed_reference"), QStringLiteral("use_speed_reference"),
            QStringLiteral("speed_ref"), QStringLiteral("velocity_reference"),
            QStringLiteral("use_velocity_reference")};
}

QStringList RunParameters::nominalPeriodKeys()
{
    return {QStringLiteral("control_period_s"), QStringLiteral("nominal_period_s"), QStringLiteral("period_s"),
            QStringLiteral("loop_period_s"), QStringLiteral("control_period")};
}

QStringList RunParameters::rateKeys()
{
    return {QStringLiteral("control_rate_hz"), QStringLiteral("rate_hz"), QStringLiteral("loop_rate_hz")};
}

QStringList RunParameters::realTimeKeys() { return {QStringLiteral("real_time"), QStringLiteral("realtime")}; }

RunParameters RunParameters::parse(const QString &text)
{
    RunParameters p;
    if (text.trimmed().isEmpty())
        return p;
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError) {
        p.parseError = QStringLiteral("not JSON (%1 at offset %2)").arg(error.errorString()).arg(error.offset);
        return p;
    }
    if (!doc.isObject()) {
        p.parseError = QStringLiteral("not a JSON object");
        return p;
    }
    p.json = doc.object();

    // A collision radius beyond 10 m or a period beyond 1 s is not one of ours.
    p.collisionRadius = find<double>(p.json, collisionRadiusKeys(), [](const QJsonValue &v) { return numberIn(v, 0.0, 10.0); });
    p.speedReference = find<bool>(p.json, speedReferenceKeys(), flag);
    p.nominalPeriod = find<double>(p.json, nominalPeriodKeys(), [](const QJsonValue &v) { return numberIn(v, 0.0, 1.0); });
    p.realTime = find<bool>(p.json, realTimeKeys(), flag);
    if (!p.nominalPeriod) {
        if (auto rate = find<double>(p.json, rateKeys(), [](const QJsonValue &v) { return numberIn(v, 1.0, 10000.0); }))
            p.nominalPeriod = FoundParameter<double>{1.0 / rate->value, rate->path};
    }
    return p;
}

QString speedReferenceVariant(const std::optional<FoundParameter<bool>> &speedReference)
{
    if (!speedReference)
        return QStringLiteral("unknown");
    return speedReference->value ? QStringLiteral("with speed reference (§6.9)")
                                 : QStringLiteral("without speed reference (§6.8)");
}

} // namespace swarm::report
