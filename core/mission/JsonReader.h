#pragma once

#include "util/Result.h"

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <optional>

namespace swarm::mission {

/// Collects the first error of a parse. Readers keep going after a failure (returning fallbacks),
/// so the parsing code reads straight through; only the first error is reported, because later
/// ones are often consequences of it.
class JsonContext
{
public:
    explicit JsonContext(QString source) : m_source(std::move(source)) {}

    /// Records `what` at the JSON path `path` ("swarm.drones[2].uri") unless an error is known.
    void fail(const QString &path, const QString &what);
    /// Records an error whose `where` already names the file (from a lower layer).
    void fail(const Error &error);
    bool failed() const { return m_error.has_value(); }
    const Error &error() const { return *m_error; }
    const QString &source() const { return m_source; }
    /// "<source>: <path>", the Error.where of a field.
    QString where(const QString &path) const;

private:
    QString m_source;
    std::optional<Error> m_error;
};

/// Typed access to one JSON object, with the object's path for error messages. Every field that
/// is present must be listed with allowOnly() first (the key "comment" is always accepted), so a
/// typo is an error rather than a silently ignored field. Numbers must be finite; ranges are the
/// business of MissionValidator, which also checks Missions built in code.
class JsonObjectReader
{
public:
    /// `value` must be an object, else the context fails and the reader reads an empty object.
    JsonObjectReader(JsonContext &context, const QJsonValue &value, QString path);

    /// Fails on the first key not in `keys`, listing the expected ones; `note` says why the list
    /// is what it is ("for taxonomy 'virtual-structure'").
    void allowOnly(const QStringList &keys, const QString &note = {});

    bool has(const QString &key) const { return m_object.contains(key); }
    /// The path of a field of this object: "<path>.<key>".
    QString path(const QString &key) const;
    const QString &path() const { return m_path; }
    JsonContext &context() const { return m_context; }

    double number(const QString &key, double fallback) const;
    double requiredNumber(const QString &key) const;
    /// An integral number in [min, max] (JSON has only doubles).
    qint64 integer(const QString &key, qint64 fallback, qint64 min, qint64 max) const;
    QString string(const QString &key, const QString &fallback) const;
    QString requiredString(const QString &key) const;
    bool boolean(const QString &key, bool fallback) const;
    Eigen::Vector3d vector3(const QString &key, const Eigen::Vector3d &fallback, bool required = false) const;
    Eigen::Vector2d vector2(const QString &key, const Eigen::Vector2d &fallback) const;
    /// An array, or an empty one (after failing if `required`).
    QJsonArray array(const QString &key, bool required) const;
    /// The value of a field that must be present (undefined after failing if it is missing).
    QJsonValue requiredValue(const QString &key, const QString &expected) const;

private:
    void missing(const QString &key, const QString &expected) const;
    std::optional<double> finiteNumber(const QJsonValue &value, const QString &path) const;

    JsonContext &m_context;
    QJsonObject m_object;
    QString m_path;
};

/// "<path>[i]" for array elements.
QString elementPath(const QString &path, qsizetype index);
/// The JSON type of a value in words, for "got ..." in messages.
QString jsonTypeName(const QJsonValue &value);

} // namespace swarm::mission
