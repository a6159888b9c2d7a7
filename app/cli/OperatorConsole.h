#pragma once

// The operator's side of `swarmstation-cli fly` on a terminal, while the engine thread flies:
// the pre-flight checklist when the script posts it, the question "Authorise N drones that
// passed? [y/N]" (or --yes), and Ctrl-C in flight (Interrupts.h): land all, then stop all.

#include "engine/EngineSnapshot.h"
#include "mission/Mission.h"
#include "session/FlightSession.h"
#include "session/TakeOffGate.h"

#include <QTextStream>

#include <optional>
#include <vector>

namespace swarm::cli {

class OperatorConsole
{
public:
    /// `talk` gets the checklist, the question and the notices; the answer is a line read from
    /// the file descriptor `input`; with `yes` nothing is asked.
    OperatorConsole(session::FlightSession &session, session::TakeOffGate &gate, engine::SnapshotPublisher &publisher,
                    const mission::Mission &mission, QTextStream &talk, int input, bool yes);

    /// Until the session's engine thread has ended by itself (the script played out).
    void run();

    /// The checklist the operator decided on; empty when the session ended before it was posted.
    const std::vector<session::DroneCheck> &checks() const { return m_checks; }
    /// Why nothing took off, when the checklist, the operator, Ctrl-C or the engine's own checks
    /// at the authorisation kept the swarm on the ground; empty otherwise.
    const QString &refusal() const { return m_refusal; }
    /// Appends what the hardware says (a dongle's USB errors, Motive's silence) to the refusal.
    void addTrouble(const QString &trouble);

private:
    void waitForChecklist();
    void decide();
    /// A line from `input`, or nothing on end of file, Ctrl-C or the end of the session.
    std::optional<QString> readAnswer();
    void watchFlight();
    /// The engine's refusals of drones ("command.refused"), one line.
    QString engineRefusals();

    session::FlightSession &m_session;
    session::TakeOffGate &m_gate;
    engine::SnapshotPublisher &m_publisher;
    const mission::Mission &m_mission;
    QTextStream &m_talk;
    const int m_input;
    const bool m_yes;
    std::vector<session::DroneCheck> m_checks;
    QString m_refusal;
    bool m_decided = false;
};

} // namespace swarm::cli
