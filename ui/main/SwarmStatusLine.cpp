#include "main/SwarmStatusLine.h"

#include "formation/ShapeKind.h"
#include "main/FormationConvergence.h"
#include "main/SessionController.h"
#include "main/SwarmTableModel.h"

#include <algorithm>

namespace swarm::ui {

namespace {

QString dronesText(int n)
{
    return n == 1 ? QStringLiteral("1 drone") : QStringLiteral("%1 drones").arg(n);
}

} // namespace

SwarmStatusLine::SwarmStatusLine(const SessionController &controller, const SwarmTableModel &swarm, QWidget *parent)
    : QLabel(parent), m_controller(controller), m_swarm(swarm)
{
    setObjectName(QStringLiteral("swarmStatusLine"));
    setToolTip(QStringLiteral("What the swarm does now and what comes next."));
    setMargin(3);
    setTextFormat(Qt::PlainText);
    QFont bold = font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.15);
    setFont(bold);
    connect(&m_swarm, &QAbstractItemModel::dataChanged, this, &SwarmStatusLine::refresh);
    connect(&m_swarm, &QAbstractItemModel::modelReset, this, &SwarmStatusLine::refresh);
    refresh();
}

void SwarmStatusLine::present(const QString &text, Tone tone)
{
    setText(text);
    // A new style sheet re-polishes the label: only when the tone changes, not at every refresh.
    if (m_tone == tone)
        return;
    m_tone = tone;
    // Text stays black on the pale tones, so the line reads on a dark desktop theme too.
    QString background;
    switch (tone) {
    case Tone::Neutral: background = QStringLiteral("#eceff1"); break;
    case Tone::UnderWay: background = QStringLiteral("#ffe082"); break;
    case Tone::Good: background = QStringLiteral("#a5d6a7"); break;
    case Tone::Bad: background = QStringLiteral("#ef9a9a"); break;
    }
    setStyleSheet(QStringLiteral("QLabel { color: black; background: %1; border-radius: 3px; }").arg(background));
}

void SwarmStatusLine::refresh()
{
    const engine::EngineSnapshot &s = m_swarm.snapshot();
    if (s.sequence != m_lastTick) {
        m_lastTick = s.sequence;
        m_loopRate.add(s.timing.loopPeriod);
    }
    Tone tone = Tone::Neutral;
    const QString text = describe(tone);
    present(text, tone);
}

QString SwarmStatusLine::describe(Tone &tone)
{
    using S = engine::FlightState;
    const int n = m_swarm.rowCount();
    if (n == 0 || !m_controller.running()) {
        tone = Tone::Neutral;
        return QStringLiteral("no session · Run ▸ Restart simulation to start one");
    }
    const QStringList names = m_swarm.names();
    auto who = [&](S state) {
        QStringList list;
        for (int i = 0; i < n; ++i) {
            if (m_swarm.state(i) == state)
                list << names.value(i);
        }
        return list;
    };
    auto count = [&](S state) { return static_cast<int>(who(state).size()); };

    if (count(S::Emergency) > 0) {
        tone = Tone::Bad;
        return QStringLiteral("emergency stop (%1): restart the drones, then authorise").arg(who(S::Emergency).join(QStringLiteral(", ")));
    }
    if (count(S::Crashed) > 0 || count(S::Lost) > 0) {
        tone = Tone::Bad;
        QStringList parts;
        if (count(S::Lost) > 0)
            parts << QStringLiteral("%1 lost, coming down blind").arg(who(S::Lost).join(QStringLiteral(", ")));
        if (count(S::Crashed) > 0)
            parts << QStringLiteral("%1 crashed: restart it once the others are down").arg(who(S::Crashed).join(QStringLiteral(", ")));
        return parts.join(QStringLiteral(" · "));
    }
    if (count(S::InFormation) > 0)
        return formationLine(tone);
    if (count(S::TakingOff) > 0) {
        tone = Tone::UnderWay;
        double highest = 0.0;
        for (const engine::DroneSample &d : m_swarm.snapshot().drones) {
            if (d.state == S::TakingOff)
                highest = std::max(highest, d.estimate.position.z());
        }
        return QStringLiteral("taking off · %1 · at %2 m, climbing · next: hover").arg(dronesText(count(S::TakingOff))).arg(highest, 0, 'f', 2);
    }
    if (count(S::Landing) > 0) {
        tone = Tone::UnderWay;
        return QStringLiteral("landing · %1 · next: motors off on the ground").arg(dronesText(count(S::Landing)));
    }
    if (count(S::Hovering) > 0) {
        tone = Tone::Neutral;
        double height = 0.0;
        for (const engine::DroneSample &d : m_swarm.snapshot().drones) {
            if (d.state == S::Hovering)
                height = std::max(height, d.referencePosition.z());
        }
        return QStringLiteral("hovering at %1 m · %2 · next: go to formation, or land").arg(height, 0, 'f', 2).arg(dronesText(count(S::Hovering)));
    }
    tone = Tone::Neutral;
    return groundLine();
}

QString SwarmStatusLine::formationLine(Tone &tone) const
{
    const engine::EngineSnapshot &s = m_swarm.snapshot();
    int flying = 0, arrived = 0;
    double worst = 0.0;
    for (int i = 0; i < m_swarm.rowCount(); ++i) {
        const engine::DroneSample &d = s.drones[static_cast<std::size_t>(i)];
        if (d.state != engine::FlightState::InFormation)
            continue;
        ++flying;
        arrived += m_swarm.inFormation(i) ? 1 : 0;
        worst = std::max(worst, FormationConvergence::error(d).value_or(0.0));
    }
    const bool allArrived = arrived == flying;
    // The engine's per-tick controller status: "ok", "untrusted" or "rejected..." from C/GMRES
    // (control::CgmresStatus), "pid" when the mission flies the per-drone PID instead.
    const QString solver = QLatin1String(s.timing.solverStatus);
    const bool pid = solver == QStringLiteral("pid");
    const bool solverOk = pid || solver == QStringLiteral("ok");
    tone = !solverOk ? Tone::Bad : allArrived ? Tone::Good : Tone::UnderWay;
    const QString shape = formation::shapeKindName(m_controller.formation().shape.kind);
    QString line = QStringLiteral("%1 formation · %2, max error %3 cm")
                       .arg(shape == QStringLiteral("v") ? QStringLiteral("V") : shape.left(1).toUpper() + shape.mid(1))
                       .arg(allArrived ? QStringLiteral("in formation") : QStringLiteral("converging (%1 of %2 there)").arg(arrived).arg(flying))
                       .arg(worst * 100.0, 0, 'f', 1);
    line += pid ? QStringLiteral(" · PID control") : QStringLiteral(" · MPC %1").arg(solver);
    if (m_loopRate.known())
        line += QStringLiteral(" · %1 Hz").arg(m_loopRate.hz(), 0, 'f', 0);
    const int others = m_swarm.rowCount() - flying;
    if (others > 0)
        line += QStringLiteral(" · %1 not in it").arg(dronesText(others));
    if (allArrived && solverOk)
        line += QStringLiteral(" · next: move, fly a trajectory or land");
    return line;
}

QString SwarmStatusLine::groundLine() const
{
    using S = engine::FlightState;
    int idle = 0, connecting = 0, ready = 0, authorised = 0, landed = 0;
    for (int i = 0; i < m_swarm.rowCount(); ++i) {
        switch (m_swarm.state(i)) {
        case S::Idle: ++idle; break;
        case S::Connecting: ++connecting; break;
        case S::Ready:
        case S::Landed:
            ++ready;
            landed += m_swarm.state(i) == S::Landed ? 1 : 0;
            authorised += m_swarm.authorised(i) ? 1 : 0;
            break;
        default: break;
        }
    }
    if (connecting > 0)
        return QStringLiteral("connecting · %1 of %2 ready").arg(ready).arg(m_swarm.rowCount());
    if (ready == 0)
        return QStringLiteral("on the ground · not connected · connect next");
    const QString where = landed == ready ? QStringLiteral("landed") : QStringLiteral("on the ground");
    QString line = authorised > 0 ? QStringLiteral("%1 · %2 authorised · take off next").arg(where).arg(authorised)
                                  : QStringLiteral("%1 · %2 ready · authorise next").arg(where).arg(ready);
    if (idle > 0)
        line += QStringLiteral(" · %1 not connected").arg(idle);
    return line;
}

} // namespace swarm::ui
