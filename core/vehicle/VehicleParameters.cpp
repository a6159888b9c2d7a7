#include "vehicle/VehicleParameters.h"

#include <Eigen/Eigenvalues>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>

#include <cmath>

namespace swarm::vehicle {

namespace {

QString field(const QString &source, const QString &name)
{
    return source + QStringLiteral(": ") + name;
}

/// Reads an optional number; a present non-number is an error.
Status readNumber(const QJsonObject &object, const QString &source, const char *key, double &out)
{
    const QString name = QString::fromLatin1(key);
    if (!object.contains(name))
        return Done{};
    const QJsonValue value = object.value(name);
    if (!value.isDouble())
        return makeError(field(source, name), QStringLiteral("expected a number"));
    out = value.toDouble();
    return Done{};
}

Status readInertia(const QJsonObject &object, const QString &source, Eigen::Matrix3d &out)
{
    const QString name = QStringLiteral("inertia");
    if (!object.contains(name))
        return Done{};
    const QJsonArray rows = object.value(name).toArray();
    if (rows.size() != 3)
        return makeError(field(source, name), QStringLiteral("expected a 3x3 array of numbers [kg m^2]"));
    for (int r = 0; r < 3; ++r) {
        const QJsonArray row = rows.at(r).toArray();
        if (row.size() != 3)
            return makeError(field(source, QStringLiteral("inertia[%1]").arg(r)),
                QStringLiteral("expected 3 numbers"));
        for (int c = 0; c < 3; ++c) {
            if (!row.at(c).isDouble())
                return makeError(field(source, QStringLiteral("inertia[%1][%2]").arg(r).arg(c)),
                    QStringLiteral("expected a number"));
            out(r, c) = row.at(c).toDouble();
        }
    }
    return Done{};
}

} // namespace

Result<VehicleParameters> VehicleParameters::fromJsonFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(path, QStringLiteral("cannot open: ") + file.errorString());
    return fromJson(file.readAll(), path);
}

Result<VehicleParameters> VehicleParameters::fromJson(const QByteArray &json, const QString &source)
{
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return makeError(source + QStringLiteral(" at byte %1").arg(parseError.offset),
            parseError.errorString());
    if (!document.isObject())
        return makeError(source, QStringLiteral("expected a JSON object"));
    const QJsonObject object = document.object();

    VehicleParameters p;
    if (object.contains(QStringLiteral("name"))) {
        if (!object.value(QStringLiteral("name")).isString())
            return makeError(field(source, QStringLiteral("name")), QStringLiteral("expected a string"));
        p.name = object.value(QStringLiteral("name")).toString();
    }
    if (object.contains(QStringLiteral("configuration"))) {
        const QString configuration = object.value(QStringLiteral("configuration")).toString();
        if (configuration == QStringLiteral("x"))
            p.configuration = MotorConfiguration::Cross;
        else if (configuration == QStringLiteral("+"))
            p.configuration = MotorConfiguration::Plus;
        else
            return makeError(field(source, QStringLiteral("configuration")),
                QStringLiteral("expected \"x\" or \"+\""));
    }

    struct NumberField
    {
        const char *key;
        double *target;
    };
    const NumberField numbers[] = {
        {"mass", &p.mass},
        {"armLength", &p.armLength},
        {"thrustA2", &p.thrustA2},
        {"thrustA1", &p.thrustA1},
        {"thrustA0", &p.thrustA0},
        {"speedB1", &p.speedB1},
        {"speedB0", &p.speedB0},
        {"torquePerThrust", &p.torquePerThrust},
        {"mapVoltage", &p.mapVoltage},
        {"motorTimeConstant", &p.motorTimeConstant},
        {"dragXY", &p.dragXY},
        {"dragZ", &p.dragZ},
        {"batteryCapacity", &p.batteryCapacity},
        {"batteryResistance", &p.batteryResistance},
        {"batteryIdleCurrent", &p.batteryIdleCurrent},
        {"batteryLoadCoefficient", &p.batteryLoadCoefficient},
        {"idleThrust", &p.idleThrust},
    };
    for (const NumberField &n : numbers) {
        if (Status s = readNumber(object, source, n.key, *n.target); !s)
            return s.error();
    }
    if (object.contains(QStringLiteral("armingRequired"))) {
        if (!object.value(QStringLiteral("armingRequired")).isBool())
            return makeError(field(source, QStringLiteral("armingRequired")), QStringLiteral("expected true or false"));
        p.armingRequired = object.value(QStringLiteral("armingRequired")).toBool();
    }
    QStringList known = {QStringLiteral("name"), QStringLiteral("comment"), QStringLiteral("configuration"),
        QStringLiteral("inertia"), QStringLiteral("armingRequired")};
    for (const NumberField &n : numbers)
        known << QString::fromLatin1(n.key);
    for (const QString &key : object.keys()) {
        if (!known.contains(key))
            return makeError(field(source, key),
                QStringLiteral("unknown field; expected one of %1").arg(known.join(QStringLiteral(", "))));
    }
    if (Status s = readInertia(object, source, p.inertia); !s)
        return s.error();
    if (Status s = p.validate(source); !s)
        return s.error();
    return p;
}

Status VehicleParameters::validate(const QString &source) const
{
    struct Positive
    {
        const char *key;
        double value;
    };
    const Positive positives[] = {
        {"mass", mass},
        {"armLength", armLength},
        {"thrustA2", thrustA2},
        {"speedB1", speedB1},
        {"torquePerThrust", torquePerThrust},
        {"mapVoltage", mapVoltage},
        {"motorTimeConstant", motorTimeConstant},
        {"batteryCapacity", batteryCapacity},
    };
    for (const Positive &f : positives) {
        if (!std::isfinite(f.value) || f.value <= 0.0)
            return makeError(field(source, QString::fromLatin1(f.key)),
                QStringLiteral("expected a finite number > 0, got %1").arg(f.value));
    }
    const double nonNegatives[] = {thrustA1, thrustA0, speedB0, dragXY, dragZ, batteryResistance,
        batteryIdleCurrent, batteryLoadCoefficient};
    const char *nonNegativeKeys[] = {"thrustA1", "thrustA0", "speedB0", "dragXY", "dragZ",
        "batteryResistance", "batteryIdleCurrent", "batteryLoadCoefficient"};
    for (std::size_t i = 0; i < std::size(nonNegatives); ++i) {
        if (!std::isfinite(nonNegatives[i]) || nonNegatives[i] < 0.0)
            return makeError(field(source, QString::fromLatin1(nonNegativeKeys[i])),
                QStringLiteral("expected a finite number >= 0, got %1").arg(nonNegatives[i]));
    }
    // Kconfig MOTORS_DEFAULT_IDLE_THRUST: range 0 15000, and only with arming required.
    if (!std::isfinite(idleThrust) || idleThrust < 0.0 || idleThrust > 15000.0)
        return makeError(field(source, QStringLiteral("idleThrust")),
            QStringLiteral("expected a motor command 0..15000, got %1").arg(idleThrust));
    if (idleThrust > 0.0 && !armingRequired)
        return makeError(field(source, QStringLiteral("idleThrust")),
            QStringLiteral("an idle thrust needs armingRequired: the firmware refuses idle thrust with auto-arming"));
    if (!inertia.allFinite() || !inertia.isApprox(inertia.transpose(), 1e-12))
        return makeError(field(source, QStringLiteral("inertia")),
            QStringLiteral("expected a finite symmetric matrix"));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
    if (eigen.eigenvalues().minCoeff() <= 0.0)
        return makeError(field(source, QStringLiteral("inertia")),
            QStringLiteral("expected a positive-definite matrix"));
    return Done{};
}

} // namespace swarm::vehicle
