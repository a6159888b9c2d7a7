#pragma once

#include "engine/EngineObserver.h"

#include <optional>
#include <span>
#include <vector>

namespace swarm::ui {

/// Whether each drone the formation controller flies (engine FlightState::InFormation) has
/// reached its slot: "converging" until its formation error (estimate to reference) is within
/// the metrics' formation threshold (log::MetricsSettings::formationThreshold, the one the run's
/// metrics use, docs/metrics.md), "in formation" from then on. A drone pushed out again returns
/// to converging once its error exceeds the threshold by kHysteresis, so mocap noise on an error
/// right at the threshold does not make the table flicker.
class FormationConvergence
{
public:
    /// [m] above the threshold before an arrived drone counts as converging again.
    static constexpr double kHysteresis = 0.005;

    /// [m] the metrics' threshold (log::MetricsSettings{}.formationThreshold).
    static double threshold();

    void reset(std::size_t droneCount);
    /// One snapshot's drones, in order.
    void update(std::span<const engine::DroneSample> drones);

    /// In formation and within the threshold (with the hysteresis above).
    bool arrived(std::size_t drone) const { return drone < m_arrived.size() && m_arrived[drone]; }
    /// The drone's distance to its reference [m], none on the ground or without a pose.
    static std::optional<double> error(const engine::DroneSample &drone);

private:
    std::vector<bool> m_arrived;
};

} // namespace swarm::ui
