#pragma once

#include "engine/EngineSnapshot.h"

#include <QObject>

#include <vector>

namespace swarm::ui {

/// Tells when a sortie ends: the drones that left the ground since the last end are all down
/// again (landed, stopped or crashed; docs/gui.md, "End of a sortie"), so the run's
/// metrics can be shown then rather than only when the session ends. A drone lost in the air is
/// not down: the sortie goes on until it is landed or stopped.
class SortieWatch : public QObject
{
    Q_OBJECT

public:
    explicit SortieWatch(QObject *parent = nullptr) : QObject(parent) {}

    /// A new session: nothing has flown.
    void reset();
    void setSnapshot(const engine::EngineSnapshot &snapshot);

signals:
    /// `drones`: the drones that flew this sortie; `t`: the engine time it ended, s.
    void sortieEnded(const std::vector<int> &drones, double t);

private:
    std::vector<bool> m_flew;
};

} // namespace swarm::ui
