#pragma once

#include "main/LoopRate.h"

#include <QLabel>

#include <cstdint>
#include <optional>

namespace swarm::ui {

class SessionController;
class SwarmTableModel;

/// One line across the window that says what the swarm does now and what comes next, in the
/// words of the swarm table ("V formation · converging, max error 15 cm · MPC ok · 100 Hz",
/// "on the ground · 4 ready · authorise next", "emergency stop: restart the drones"), on a
/// colour for how it goes: neutral on the ground, amber while under way (taking off,
/// converging, landing), green in formation, red when a drone is stopped, lost or crashed.
/// It reads the swarm table's model, so the line and the table never disagree.
class SwarmStatusLine : public QLabel
{
    Q_OBJECT

public:
    SwarmStatusLine(const SessionController &controller, const SwarmTableModel &swarm, QWidget *parent = nullptr);

private:
    enum class Tone { Neutral, UnderWay, Good, Bad };

    void refresh();
    void present(const QString &text, Tone tone);
    QString describe(Tone &tone);
    QString formationLine(Tone &tone) const;
    QString groundLine() const;

    const SessionController &m_controller;
    const SwarmTableModel &m_swarm;
    LoopRate m_loopRate;
    std::uint64_t m_lastTick = 0;
    std::optional<Tone> m_tone; ///< the one its style sheet shows
};

} // namespace swarm::ui
