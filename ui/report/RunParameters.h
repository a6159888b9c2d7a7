#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>

namespace swarm::report {

/// A value found in runs.parameters_json, with the dotted path it was found under.
template <typename T>
struct FoundParameter
{
    T value{};
    QString path; ///< e.g. "mpc.collisionRadius"
};

/// What the report reads from runs.parameters_json. The file format leaves that JSON to the
/// controller that wrote the run, so every lookup is defensive: keys are matched without regard
/// to case, '_' or '-', at any depth, and a value of the wrong type or out of range is ignored.
struct RunParameters
{
    QJsonObject json;
    QString parseError; ///< why the text was not a JSON object; empty if it was (or was empty)

    std::optional<FoundParameter<double>> collisionRadius; ///< R_r [m], thesis §4.4
    std::optional<FoundParameter<bool>> speedReference;    ///< thesis §6.8 (false) / §6.9 (true)
    std::optional<FoundParameter<double>> nominalPeriod;   ///< control period [s]
    /// false: a simulation run faster than real time, on a virtual clock (periods are exact)
    std::optional<FoundParameter<bool>> realTime;

    static RunParameters parse(const QString &text);

    /// The key names each lookup accepts, for the "not available" notes.
    static QStringList collisionRadiusKeys();
    static QStringList speedReferenceKeys();
    static QStringList nominalPeriodKeys();
    static QStringList rateKeys();
    static QStringList realTimeKeys();
};

/// "with speed reference (§6.9)" / "without speed reference (§6.8)" / "unknown".
QString speedReferenceVariant(const std::optional<FoundParameter<bool>> &speedReference);

} // namespace swarm::report
