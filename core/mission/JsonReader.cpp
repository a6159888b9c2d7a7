#include "mission/JsonReader.h"

#include <cmath>

namespace swarm::mission {

void JsonContext::fail(const QString &path, const QString &what)
{
    if (!m_error)
        m_error = makeError(where(path), what);
}

void JsonContext::fail(const Error &error)
{
    if (!m_error)
        m_error = error;
}

QString JsonContext::where(const QString &path) const
{
    return path.isEmpty() ? m_source : m_source + QStringLiteral(": ") + path;
}

QString elementPath(const QString &path, qsizetype index)
{
    return path + QStringLiteral("[%1]").arg(index);
}

QString jsonTypeName(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return QStringLiteral("a boolean");
    case QJsonValue::Double:
        return QStringLiteral("a number");
    case QJsonValue::String:
        return QStringLiteral("a string");
    case QJsonValue::Array:
        return QStringLiteral("an array");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    case QJsonValue::Undefined:
        break;
    }
    return QStringLiteral("nothing");
}

JsonObjectReader::JsonObjectReader(JsonContext &context, const QJsonValue &value, QString path)
    : m_context(context), m_path(std::move(path))
{
    if (value.isObject())
        m_object = value.toObject();
    else if (!value.isUndefined())
        m_context.fail(m_path, QStringLiteral("expected an object, got %1").arg(jsonTypeName(value)));
}

void JsonObjectReader::allowOnly(const QStringList &keys, const QString &note)
{
    for (auto it = m_object.constBegin(); it != m_object.constEnd(); ++it) {
        if (it.key() == QStringLiteral("comment")) {
            if (!it.value().isString())
                m_context.fail(path(it.key()), QStringLiteral("expected a string"));
            continue;
        }
        if (!keys.contains(it.key())) {
            m_context.fail(path(it.key()), QStringLiteral("unknown field; expected one of: %1%2")
                                               .arg(keys.join(QStringLiteral(", ")),
                                                   note.isEmpty() ? QString() : QStringLiteral(" (") + note + QLatin1Char(')')));
            return;
        }
    }
}

QString JsonObjectReader::path(const QString &key) const
{
    return m_path.isEmpty() ? key : m_path + QLatin1Char('.') + key;
}

void JsonObjectReader::missing(const QString &key, const QString &expected) const
{
    m_context.fail(path(key), QStringLiteral("missing required field; expected %1").arg(expected));
}

std::optional<double> JsonObjectReader::finiteNumber(const QJsonValue &value, const QString &where) const
{
    if (!value.isDouble()) {
        m_context.fail(where, QStringLiteral("expected a number, got %1").arg(jsonTypeName(value)));
        return std::nullopt;
    }
    const double number = value.toDouble();
    if (!std::isfinite(number)) {
        m_context.fail(where, QStringLiteral("expected a finite number"));
        return std::nullopt;
    }
    return number;
}

double JsonObjectReader::number(const QString &key, double fallback) const
{
    if (!has(key))
        return fallback;
    return finiteNumber(m_object.value(key), path(key)).value_or(fallback);
}

double JsonObjectReader::requiredNumber(const QString &key) const
{
    if (!has(key)) {
        missing(key, QStringLiteral("a number"));
        return 0.0;
    }
    return number(key, 0.0);
}

qint64 JsonObjectReader::integer(const QString &key, qint64 fallback, qint64 min, qint64 max) const
{
    if (!has(key))
        return fallback;
    const std::optional<double> number = finiteNumber(m_object.value(key), path(key));
    if (!number)
        return fallback;
    const QString expected = QStringLiteral("expected an integer in [%1, %2], got %3").arg(min).arg(max);
    if (std::floor(*number) != *number || *number < static_cast<double>(min)
        || *number > static_cast<double>(max)) {
        m_context.fail(path(key), expected.arg(*number));
        return fallback;
    }
    return static_cast<qint64>(*number);
}

QString JsonObjectReader::string(const QString &key, const QString &fallback) const
{
    if (!has(key))
        return fallback;
    const QJsonValue value = m_object.value(key);
    if (!value.isString()) {
        m_context.fail(path(key), QStringLiteral("expected a string, got %1").arg(jsonTypeName(value)));
        return fallback;
    }
    return value.toString();
}

QString JsonObjectReader::requiredString(const QString &key) const
{
    if (!has(key)) {
        missing(key, QStringLiteral("a string"));
        return {};
    }
    return string(key, {});
}

bool JsonObjectReader::boolean(const QString &key, bool fallback) const
{
    if (!has(key))
        return fallback;
    const QJsonValue value = m_object.value(key);
    if (!value.isBool()) {
        m_context.fail(path(key), QStringLiteral("expected true or false, got %1").arg(jsonTypeName(value)));
        return fallback;
    }
    return value.toBool();
}

Eigen::Vector3d JsonObjectReader::vector3(const QString &key, const Eigen::Vector3d &fallback,
                                          bool required) const
{
    if (!has(key)) {
        if (required)
            missing(key, QStringLiteral("[x, y, z] in metres"));
        return fallback;
    }
    const QJsonValue value = m_object.value(key);
    const QJsonArray array = value.toArray();
    if (!value.isArray() || array.size() != 3) {
        m_context.fail(path(key), QStringLiteral("expected an array of 3 numbers [x, y, z], got %1")
                                      .arg(value.isArray() ? QStringLiteral("%1 elements").arg(array.size())
                                                           : jsonTypeName(value)));
        return fallback;
    }
    Eigen::Vector3d out = fallback;
    for (int i = 0; i < 3; ++i)
        out[i] = finiteNumber(array.at(i), elementPath(path(key), i)).value_or(fallback[i]);
    return out;
}

Eigen::Vector2d JsonObjectReader::vector2(const QString &key, const Eigen::Vector2d &fallback) const
{
    if (!has(key))
        return fallback;
    const QJsonValue value = m_object.value(key);
    const QJsonArray array = value.toArray();
    if (!value.isArray() || array.size() != 2) {
        m_context.fail(path(key), QStringLiteral("expected an array of 2 numbers [x, y], got %1")
                                      .arg(value.isArray() ? QStringLiteral("%1 elements").arg(array.size())
                                                           : jsonTypeName(value)));
        return fallback;
    }
    Eigen::Vector2d out = fallback;
    for (int i = 0; i < 2; ++i)
        out[i] = finiteNumber(array.at(i), elementPath(path(key), i)).value_or(fallback[i]);
    return out;
}

QJsonArray JsonObjectReader::array(const QString &key, bool required) const
{
    if (!has(key)) {
        if (required)
            missing(key, QStringLiteral("an array"));
        return {};
    }
    const QJsonValue value = m_object.value(key);
    if (!value.isArray()) {
        m_context.fail(path(key), QStringLiteral("expected an array, got %1").arg(jsonTypeName(value)));
        return {};
    }
    return value.toArray();
}

QJsonValue JsonObjectReader::requiredValue(const QString &key, const QString &expected) const
{
    if (!has(key)) {
        missing(key, expected);
        return QJsonValue(QJsonValue::Undefined);
    }
    return m_object.value(key);
}

} // namespace swarm::mission
