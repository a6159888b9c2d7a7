#include "session/SessionResult.h"

#include <QJsonArray>

namespace swarm::session {

QJsonObject SessionResult::toJson() const
{
    QJsonArray states;
    for (engine::FlightState s : finalStates)
        states.append(QString::fromLatin1(engine::toString(s)));
    return QJsonObject{
        {QStringLiteral("run_id"), runId},
        {QStringLiteral("status"), finished ? QStringLiteral("finished") : QStringLiteral("aborted")},
        {QStringLiteral("abort_reason"), finished ? QJsonValue() : QJsonValue(abortReason)},
        {QStringLiteral("completed"), completed},
        {QStringLiteral("flew"), flew},
        {QStringLiteral("ended_early"), endedEarly},
        {QStringLiteral("failure"), failure.isEmpty() ? QJsonValue() : QJsonValue(failure)},
        {QStringLiteral("simulated_s"), runSeconds},
        {QStringLiteral("wall_s"), wallSeconds},
        {QStringLiteral("final_states"), states},
        {QStringLiteral("records_written"), static_cast<double>(storeStats.written)},
        {QStringLiteral("records_dropped"), static_cast<double>(storeStats.dropped)},
    };
}

} // namespace swarm::session
