#include "OperatorConsole.h"

#include "FlightReport.h"
#include "Interrupts.h"
#include "PreflightChecklist.h"

#include <QStringList>

#include <chrono>
#include <thread>

#include <poll.h>
#include <unistd.h>

namespace swarm::cli {

namespace {

using namespace std::chrono_literals;
constexpr auto kLook = 50ms; // how often the console looks at Ctrl-C, the gate and the session

} // namespace

OperatorConsole::OperatorConsole(session::FlightSession &session, session::TakeOffGate &gate, engine::SnapshotPublisher &publisher,
                                 const mission::Mission &mission, QTextStream &talk, int input, bool yes)
    : m_session(session), m_gate(gate), m_publisher(publisher), m_mission(mission), m_talk(talk), m_input(input), m_yes(yes)
{
}

void OperatorConsole::run()
{
    waitForChecklist();
    if (!m_decided)
        decide();
    watchFlight();
    if (m_refusal.isEmpty() && !m_session.engine().anyFlew()) {
        // Everything passed the checklist, yet the engine's own checks at the authorisation (a
        // dongle unplugged, Motive gone since) kept every drone down: its reasons name them.
        const QString refusals = engineRefusals();
        if (!refusals.isEmpty())
            m_refusal = QStringLiteral("nothing takes off: the checks at the authorisation failed since the checklist: %1").arg(refusals);
    }
}

void OperatorConsole::waitForChecklist()
{
    m_talk << QStringLiteral("Connecting %1 drones; the checklist follows once they are ready and tracked (at most %2 s).\n")
                  .arg(m_mission.drones.size()).arg(m_session.engine().settings().connectTimeout + 1.0);
    m_talk.flush();
    while (m_session.running()) {
        if (interruptCount() > 0) {
            m_gate.decide({});
            m_decided = true;
            m_refusal = QStringLiteral("interrupted (SIGINT) before the take-off: nothing takes off");
            return;
        }
        if (std::optional<std::vector<session::DroneCheck>> checks = m_gate.waitForChecks(kLook)) {
            m_checks = std::move(*checks);
            printChecklist(m_talk, m_mission, m_checks);
            return;
        }
    }
    m_decided = true; // the session ended on its own before the checklist (its failure says why)
}

void OperatorConsole::decide()
{
    m_decided = true;
    const engine::DroneSelection cleared = clearedDrones(m_checks);
    const int needed = std::max(1, m_mission.preflight.minDrones);
    const QString failures = checklistFailures(m_mission, m_checks);
    if (static_cast<int>(cleared.size()) < needed) {
        m_gate.decide({});
        m_refusal = QStringLiteral("nothing takes off: %1 of %2 drones passed the pre-flight check, %3 needed (preflight.minDrones): %4")
                        .arg(cleared.size()).arg(m_checks.size()).arg(needed).arg(failures);
        return;
    }
    if (!failures.isEmpty())
        m_talk << QStringLiteral("Staying on the ground: %1\n").arg(failures);
    if (!m_yes) {
        m_talk << QStringLiteral("Authorise %1 drones that passed? [y/N] ").arg(cleared.size());
        m_talk.flush();
        const std::optional<QString> answer = readAnswer();
        if (!isatty(m_input))
            m_talk << '\n'; // a terminal echoed the operator's Enter; a pipe did not
        const QString word = answer.value_or(QString()).trimmed().toLower();
        if (word != QStringLiteral("y") && word != QStringLiteral("yes")) {
            m_gate.decide({});
            m_refusal = interruptCount() > 0 ? QStringLiteral("interrupted (SIGINT) before the take-off: nothing takes off")
                                             : QStringLiteral("not authorised by the operator: nothing takes off");
            return;
        }
    }
    m_talk << QStringLiteral("Authorised %1 drones; taking off.\n").arg(cleared.size());
    m_talk.flush();
    m_gate.decide(cleared);
}

std::optional<QString> OperatorConsole::readAnswer()
{
    QByteArray line;
    while (m_session.running() && interruptCount() == 0) {
        pollfd fd{m_input, POLLIN, 0};
        if (::poll(&fd, 1, static_cast<int>(kLook.count())) <= 0)
            continue; // nothing yet, or a signal (EINTR): look again
        char c = 0;
        const ssize_t n = ::read(m_input, &c, 1);
        if (n <= 0)
            return line.isEmpty() ? std::nullopt : std::optional<QString>(QString::fromLocal8Bit(line));
        if (c == '\n')
            return QString::fromLocal8Bit(line);
        line += c;
    }
    return std::nullopt;
}

void OperatorConsole::watchFlight()
{
    int handled = 0;
    auto sinceLand = std::chrono::steady_clock::now();
    engine::EngineSnapshot snapshot;
    while (m_session.running()) {
        std::this_thread::sleep_for(kLook);
        const int interrupts = interruptCount();
        if (interrupts >= 2 && handled < 2) {
            m_session.engine().commands().push(engine::StopCommand{});
            m_session.markAborted(QStringLiteral("interrupted twice (SIGINT): motors stopped"));
            m_talk << "swarmstation-cli: interrupted again: stopping every drone's motors\n";
            m_talk.flush();
            handled = 2;
        } else if (interrupts == 1 && handled == 0) {
            m_session.engine().commands().push(engine::LandCommand{});
            m_session.markAborted(QStringLiteral("interrupted (SIGINT): every drone was told to land"));
            m_talk << "swarmstation-cli: interrupted: landing every drone (Ctrl-C again stops the motors)\n";
            m_talk.flush();
            handled = 1;
            sinceLand = std::chrono::steady_clock::now();
        } else if (handled == 1 && std::chrono::steady_clock::now() - sinceLand > 500ms) {
            // The script plays on: a take-off it had already sent when Ctrl-C came is landed too.
            m_publisher.read(snapshot);
            const bool climbing = std::any_of(snapshot.drones.begin(), snapshot.drones.end(), [](const engine::DroneSample &d) {
                return engine::isAirborne(d.state) && d.state != engine::FlightState::Landing;
            });
            if (climbing)
                m_session.engine().commands().push(engine::LandCommand{});
            sinceLand = std::chrono::steady_clock::now();
        }
    }
}

void OperatorConsole::addTrouble(const QString &trouble)
{
    if (!trouble.isEmpty())
        m_refusal += QStringLiteral("; ") + trouble;
}

QString OperatorConsole::engineRefusals()
{
    std::vector<engine::EngineEvent> events;
    m_publisher.takeEvents(events);
    QStringList lines;
    for (const engine::EngineEvent &e : events) {
        if (e.kind == QStringLiteral("command.refused") && e.drone >= 0) {
            const std::size_t i = static_cast<std::size_t>(e.drone);
            lines << QStringLiteral("%1 (%2): %3").arg(droneName(m_mission, i), i < m_mission.drones.size() ? m_mission.drones[i].uri.toString() : QString(), e.message);
        }
    }
    return lines.join(QStringLiteral("; "));
}

} // namespace swarm::cli
