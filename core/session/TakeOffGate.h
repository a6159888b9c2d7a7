#pragma once

#include "engine/EngineCommand.h"
#include "engine/FlightState.h"
#include "engine/PreflightCheck.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <vector>

namespace swarm::session {

/// One drone as the pre-flight found it, when the swarm was on the ground and settled.
struct DroneCheck
{
    engine::FlightState state = engine::FlightState::Idle;
    engine::PreflightReport report;
};

/// The operator's word between the pre-flight check and the first take-off (swarmstation-cli
/// fly; docs/engine.md, "Pre-flight and authorisation"). The mission script, on the
/// engine thread, posts every drone's checklist once the swarm has connected and keeps the
/// drones on the ground; the operator's thread reads the checklist and answers. Neither side
/// waits on the other while holding the engine: the script only looks at the answer.
class TakeOffGate
{
public:
    /// Engine thread: the checklist of every drone, once.
    void post(std::vector<DroneCheck> checks);
    /// Engine thread: the operator's answer so far; nothing while undecided. An empty selection
    /// is a refusal (never "every drone", as it is in an engine command).
    std::optional<engine::DroneSelection> answer() const;

    /// Operator thread: the checklist once posted, waiting at most `timeout`.
    std::optional<std::vector<DroneCheck>> waitForChecks(std::chrono::milliseconds timeout) const;
    /// Operator thread: these drones may take off (AuthoriseCommand); empty: none may.
    void decide(engine::DroneSelection drones);

private:
    mutable std::mutex m_mutex;
    mutable std::condition_variable m_posted;
    std::optional<std::vector<DroneCheck>> m_checks;
    std::optional<engine::DroneSelection> m_answer;
};

} // namespace swarm::session
