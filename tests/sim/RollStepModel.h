#pragma once

// An independent model of the Crazyflie's roll-step response, for tst_attitudestep: the firmware's
// attitude cascade on a linearised rigid body, written from the firmware's sources and the
// vehicle's physical parameters only (no core/vehicle controller, mixer or dynamics code):
//  - the cascade: attitude_pid_controller.c at ATTITUDE_RATE 500 Hz, roll angle PID -> roll rate
//    setpoint -> roll rate PID -> int16 roll command; each PID as src/utils/src/pid.c computes it
//    (integral of e dt clamped to +-integration limit, then ki times it; derivative on the
//    measurement), gains from src/platform/interface/platform_defaults_cf2.h (PID_ROLL_KP 6,
//    PID_ROLL_KI 3, PID_ROLL_KD 0, limit 20; PID_ROLL_RATE_KP 250, KI 500, KD 2.5, limit 33.3);
//  - the mixer: power_distribution_quadrotor.c gives each motor of the X frame +-roll/2, so the
//    two motors on either side of the x axis change thrust by k roll/2 each, k the slope of the
//    thrust map at the hover command, at a lever arm of armLength / sqrt(2);
//  - the motors: a first-order lag (motorTimeConstant) between command and thrust;
//  - the body: one axis, Ixx phi'' = torque (small angles, no cross-coupling).
// The constants it takes from vehicle::VehicleParameters are physical (mass, inertia, arm, the
// thrust map of Förster 2015 and the motor time constant), not behaviour.

#include "vehicle/StandardGravity.h"
#include "vehicle/VehicleParameters.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarm::testsupport {

/// Settling, overshoot and steady error of a roll step, measured the same way on any response.
struct StepFigures
{
    double settlingTime = -1.0; ///< s from the step until the roll stays within +-1 deg
    double overshootPercent = 0.0;
    double steadyError = 0.0; ///< deg, mean 1.0-1.5 s after the step minus the step
};

/// Accumulates a response sample by sample (time since the step, roll in deg).
class StepMeter
{
public:
    explicit StepMeter(double stepDeg) : m_step(stepDeg) {}

    void add(double sinceStep, double rollDeg)
    {
        m_peak = std::max(m_peak, rollDeg);
        if (std::abs(rollDeg - m_step) > 1.0)
            m_settledAt = -1.0;
        else if (m_settledAt < 0.0)
            m_settledAt = sinceStep;
        if (sinceStep > 1.0) {
            m_tailSum += rollDeg;
            ++m_tailCount;
        }
    }

    StepFigures figures() const
    {
        return {m_settledAt, (m_peak - m_step) / m_step * 100.0, m_tailCount ? m_tailSum / m_tailCount - m_step : 0.0};
    }

private:
    double m_step;
    double m_peak = 0.0;
    double m_settledAt = -1.0;
    double m_tailSum = 0.0;
    int m_tailCount = 0;
};

/// The linear cascade's response to a roll step of stepDeg from level hover, over `seconds`.
inline StepFigures linearCascadeRollStep(const vehicle::VehicleParameters &p, double stepDeg, double seconds)
{
    constexpr double kControlPeriod = 1.0 / 500.0; // s, ATTITUDE_RATE
    constexpr int kSubsteps = 20;                  // body and motor integrated at 10 kHz
    constexpr double kRadToDeg = 180.0 / std::numbers::pi;

    // Hover: each motor carries m g / 4; the command c0 solving a2 c^2 + a1 c + a0 = m g / 4.
    const double hoverThrust = p.mass * vehicle::kStandardGravity / 4.0;
    const double c0 = (-p.thrustA1 + std::sqrt(p.thrustA1 * p.thrustA1 - 4.0 * p.thrustA2 * (p.thrustA0 - hoverThrust)))
        / (2.0 * p.thrustA2);
    const double thrustSlope = 2.0 * p.thrustA2 * c0 + p.thrustA1; // N per command unit
    // Four motors at +-roll/2 each, lever arm L / sqrt(2): torque = sqrt(2) L k roll.
    const double rollAcceleration =
        std::numbers::sqrt2 * p.armLength * thrustSlope / p.inertia(0, 0) * kRadToDeg; // deg/s^2 per unit

    double roll = 0.0, rate = 0.0;         // deg, deg/s
    double command = 0.0, effective = 0.0; // int16 roll command, and what the lagging motors deliver
    double angleIntegral = 0.0, rateIntegral = 0.0, previousRate = 0.0;
    bool first = true;
    StepMeter meter(stepDeg);
    const double h = kControlPeriod / kSubsteps;
    for (double t = 0.0; t < seconds; t += kControlPeriod) {
        const double angleError = stepDeg - roll;
        angleIntegral = std::clamp(angleIntegral + angleError * kControlPeriod, -20.0, 20.0);
        const double rateSetpoint = 6.0 * angleError + 3.0 * angleIntegral;
        const double rateError = rateSetpoint - rate;
        rateIntegral = std::clamp(rateIntegral + rateError * kControlPeriod, -33.3, 33.3);
        const double rateDerivative = first ? 0.0 : -(rate - previousRate) / kControlPeriod;
        previousRate = rate;
        first = false;
        command = std::clamp(250.0 * rateError + 500.0 * rateIntegral + 2.5 * rateDerivative, -32767.0, 32767.0);
        for (int i = 0; i < kSubsteps; ++i) {
            effective += (command - effective) * h / p.motorTimeConstant;
            rate += rollAcceleration * effective * h;
            roll += rate * h;
            meter.add(t + (i + 1) * h, roll);
        }
    }
    return meter.figures();
}

} // namespace swarm::testsupport
