#include "engine/CommandQueue.h"

#include <QStringList>

namespace swarm::engine {

const char *commandName(const EngineCommand &command)
{
    struct Name
    {
        const char *operator()(const ConnectCommand &) const { return "connect"; }
        const char *operator()(const TakeOffCommand &) const { return "take_off"; }
        const char *operator()(const GoToFormationCommand &) const { return "go_to_formation"; }
        const char *operator()(const DisconnectCommand &) const { return "disconnect"; }
        const char *operator()(const MoveFormationCommand &) const { return "move_formation"; }
        const char *operator()(const ChangeFormationCommand &) const { return "change_formation"; }
        const char *operator()(const SetControllerCommand &) const { return "set_controller"; }
        const char *operator()(const AuthoriseCommand &) const { return "authorise"; }
        const char *operator()(const ArmCommand &c) const { return c.arm ? "arm" : "disarm"; }
        const char *operator()(const RestartCommand &) const { return "restart"; }
        const char *operator()(const HoldCommand &) const { return "hold"; }
        const char *operator()(const LandCommand &) const { return "land"; }
        const char *operator()(const StopCommand &) const { return "stop"; }
        const char *operator()(const EmergencyStopCommand &) const { return "emergency_stop"; }
    };
    return std::visit(Name{}, command);
}

QString selectionText(const DroneSelection &drones)
{
    if (drones.empty())
        return QStringLiteral("all drones");
    QStringList names;
    for (int d : drones)
        names << QString::number(d);
    return QStringLiteral("drones %1").arg(names.join(QStringLiteral(", ")));
}

void CommandQueue::push(EngineCommand command)
{
    const std::lock_guard lock(m_mutex);
    m_commands.push_back(std::move(command));
}

void CommandQueue::drain(std::deque<EngineCommand> &out)
{
    out.clear();
    const std::lock_guard lock(m_mutex);
    out.swap(m_commands);
}

bool CommandQueue::empty() const
{
    const std::lock_guard lock(m_mutex);
    return m_commands.empty();
}

} // namespace swarm::engine
