#include "log/RunTables.h"

#include <array>

namespace swarm::log {

namespace {

using K = ColumnKind;

constexpr std::array<RunColumn, 9> runsColumns{{
    {"id", K::Integer, "run id"},
    {"started_at", K::Text, "ISO-8601 UTC wall-clock start"},
    {"mission_name", K::Text, ""},
    {"mission_json", K::Text, "the mission file as flown (JSON)"},
    {"controller", K::Text, "e.g. cgmres-mpc"},
    {"parameters_json", K::Text, "controller and engine parameters (JSON)"},
    {"software_version", K::Text, "SwarmStation version that wrote the run"},
    {"status", K::Text, "running, finished or aborted"},
    {"ended_at", K::Text, "ISO-8601 UTC; empty while running"},
}};

constexpr std::array<RunColumn, 5> dronesColumns{{
    {"run_id", K::Integer, ""},
    {"drone", K::Integer, "0-based index used by every other file"},
    {"name", K::Text, "e.g. cf0"},
    {"uri", K::Text, "radio URI"},
    {"rigid_body_id", K::Integer, "motion-capture rigid body id; empty if none"},
}};

constexpr std::array<RunColumn, 21> samplesColumns{{
    {"run_id", K::Integer, ""},
    {"drone", K::Integer, ""},
    {"t", K::Real, "s since run start"},
    {"x", K::Real, "estimated position, m (world frame, z up)"},
    {"y", K::Real, "m"},
    {"z", K::Real, "m"},
    {"vx", K::Real, "estimated velocity, m/s"},
    {"vy", K::Real, "m/s"},
    {"vz", K::Real, "m/s"},
    {"yaw", K::Real, "rad"},
    {"ref_x", K::Real, "reference position, m"},
    {"ref_y", K::Real, "m"},
    {"ref_z", K::Real, "m"},
    {"ref_vx", K::Real, "reference velocity, m/s"},
    {"ref_vy", K::Real, "m/s"},
    {"ref_vz", K::Real, "m/s"},
    {"cmd_roll_deg", K::Real, "commanded roll, degrees (as sent over CRTP)"},
    {"cmd_pitch_deg", K::Real, "commanded pitch, degrees"},
    {"cmd_yaw_rate_dps", K::Real, "commanded yaw rate, deg/s"},
    {"cmd_thrust", K::Integer, "commanded thrust, 0..65535 (16-bit CRTP)"},
    {"flight_state", K::Integer, "code, see the flight state codes below"},
}};

constexpr std::array<RunColumn, 10> timingColumns{{
    {"run_id", K::Integer, ""},
    {"tick", K::Integer, "tick number from 0"},
    {"t", K::Real, "s since run start"},
    {"loop_period_s", K::Real, "measured period since the previous tick, s"},
    {"controller_s", K::Real, "controller step time, s"},
    {"latency_s", K::Real, "age of the mocap frame when the setpoints left, s"},
    {"residual", K::Real, "solver optimality residual, dimensionless"},
    {"status", K::Text, "solver status, e.g. ok"},
    {"share_messages", K::Integer, "state shares the drones sent this tick (decentralized MPC; 0 for the others)", 5},
    {"shares_lost", K::Integer, "of them not delivered this tick", 5},
}};

constexpr std::array<RunColumn, 6> eventsColumns{{
    {"id", K::Integer, "insertion order"},
    {"run_id", K::Integer, ""},
    {"t", K::Real, "s since run start"},
    {"drone", K::Integer, "empty for swarm-wide events"},
    {"kind", K::Text, "dotted category: mission.*, safety.*, run.aborted, log.*"},
    {"message", K::Text, "human-readable detail"},
}};

constexpr std::array<RunColumn, 5> radioPacketsColumns{{
    {"run_id", K::Integer, ""},
    {"t", K::Real, "s since run start"},
    {"drone", K::Integer, ""},
    {"direction", K::Text, "up (PC to drone) or down (ack payload, drone to PC)"},
    {"bytes", K::Blob, "the CRTP packet including its header byte, hexadecimal (2 digits a byte)"},
}};

constexpr std::array<RunColumn, 7> telemetryColumns{{
    {"run_id", K::Integer, ""},
    {"drone", K::Integer, ""},
    {"t", K::Real, "s since run start"},
    {"battery_v", K::Real, "pm.vbat, V; empty until the log block streams"},
    {"link_quality_pct", K::Real, "acked share of the recent packets, %"},
    {"supervisor_state", K::Integer, "supervisor.info, the whole 16-bit field; empty when unknown"},
    {"supervisor_known", K::Integer, "the bits of supervisor_state the drone reported; empty when unknown", 4},
}};

constexpr std::array<RunColumn, 7> studyRunsColumns{{
    {"study_id", K::Integer, "the study (table studies) that flew the run", 5},
    {"run_id", K::Integer, "", 5},
    {"mission", K::Text, "the mission's name", 5},
    {"controller", K::Text, "controller kind, e.g. decentralized_mpc", 5},
    {"drones", K::Integer, "drone count of the cell", 5},
    {"seed", K::Integer, "the cell's seed", 5},
    {"faults", K::Integer, "1 with the study's faults, 0 without", 5},
}};

constexpr std::array<RunTable, 8> tables{{
    {"runs", "id", "id", "the run itself (one row)", runsColumns},
    {"drones", "run_id", "drone", "the drones of the run", dronesColumns},
    {"samples", "run_id", "t, drone", "one row per drone per control tick", samplesColumns},
    {"timing", "run_id", "t, tick", "one row per control tick", timingColumns},
    {"events", "run_id", "t, id", "what happened, as it happened", eventsColumns},
    {"radio_packets", "run_id", "t, rowid", "raw radio packets", radioPacketsColumns},
    {"telemetry", "run_id", "t, drone", "onboard telemetry per drone", telemetryColumns, 2},
    {"study_runs", "run_id", "run_id", "the comparison-study cell the run flew (none outside a study)", studyRunsColumns, 5},
}};

} // namespace

std::span<const RunTable> runTables()
{
    return tables;
}

} // namespace swarm::log
