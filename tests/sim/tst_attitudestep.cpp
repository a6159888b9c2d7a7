#include "RollStepModel.h"
#include "SimFixture.h"

#include <QtTest>

#include <cmath>

using namespace swarm;
using namespace swarm::testsupport;

/// A 10° roll step sent as RPYT bytes over the simulated radio to a hovering drone: the response
/// of the onboard cascade with motor lag, sensor noise, radio latency and loss, measured on the
/// simulator's true roll (docs/simulation.md §"Attitude step"). Two checks:
///  - rollStepMatchesTheFirmwareCascade, the independent one: the figures agree with the linear
///    model of the firmware's PID cascade on the rigid body (RollStepModel.h), computed from the
///    firmware's gains and the vehicle's physical parameters;
///  - rollStepRegressionGuard: the bands around the figures this implementation produced (seed 1),
///    a regression guard, not a statement of what is physically right.
class TestAttitudeStep : public QObject
{
    Q_OBJECT

    static constexpr double kStepDeg = 10.0;
    StepFigures m_simulated;

private slots:
    void initTestCase()
    {
        ClosedLoop loop(lineOfDrones(1));
        loop.runUntil(3.0); // take off and settle at 1 m
        const double stepTime = loop.world.time();
        loop.controller.setRollOverride(0, kStepDeg);
        constexpr double kRadToDeg = 180.0 / M_PI;
        StepMeter meter(kStepDeg);
        loop.runUntil(stepTime + 1.5, [&](double t) {
            meter.add(t - stepTime, loop.world.drone(0).state().body.euler.x() * kRadToDeg);
        });
        m_simulated = meter.figures();
        qInfo("simulated roll step: settling %.3f s (1 deg band), overshoot %.1f %%, steady error %.3f deg",
              m_simulated.settlingTime, m_simulated.overshootPercent, m_simulated.steadyError);
    }

    void rollStepMatchesTheFirmwareCascade()
    {
        const StepFigures model = linearCascadeRollStep(vehicle::VehicleParameters{}, kStepDeg, 1.5);
        qInfo("linear firmware cascade: settling %.3f s, overshoot %.1f %%, steady error %.3f deg", model.settlingTime,
              model.overshootPercent, model.steadyError);
        QVERIFY(model.settlingTime > 0.0);
        QVERIFY(m_simulated.settlingTime > 0.0);
        // The rate loop is about ten times faster than the angle loop, so the figures are set by
        // the angle PID (kp 6, ki 3) and the cascade's structure, units and 500 Hz period: angle
        // kp 5 or 7, ki 2 or 4 move the model's overshoot by 1.4-2 points and its settling by
        // 0.015-0.04 s; an inner loop an order of magnitude off (a tenth of the torque per command)
        // takes the overshoot to 21 %. A 30 % error in inertia, lever arm or motor lag moves the
        // figures by less than the bands (a limit of this check). What the model leaves out (noise,
        // radio latency and loss, the 10 ms sampling of the measurement, the nonlinear body, the
        // position loop's thrust) was worth 0.012 s, 0.1 points and 0.02 deg (seed 1).
        QVERIFY2(std::abs(m_simulated.settlingTime - model.settlingTime) < 0.03,
                 qPrintable(QStringLiteral("settling: simulated %1 s, model %2 s")
                                .arg(m_simulated.settlingTime)
                                .arg(model.settlingTime)));
        QVERIFY2(std::abs(m_simulated.overshootPercent - model.overshootPercent) < 1.0,
                 qPrintable(QStringLiteral("overshoot: simulated %1 %, model %2 %")
                                .arg(m_simulated.overshootPercent)
                                .arg(model.overshootPercent)));
        QVERIFY2(std::abs(m_simulated.steadyError - model.steadyError) < 0.12,
                 qPrintable(QStringLiteral("steady error: simulated %1 deg, model %2 deg")
                                .arg(m_simulated.steadyError)
                                .arg(model.steadyError)));
    }

    void rollStepRegressionGuard()
    {
        // Regression guard: the figures this implementation measured (seed 1): settling 0.31 s,
        // overshoot 5.8 %, steady error +0.5 deg (the rate loop's integral bleeding off); the
        // bands leave room for noise, not for a changed model.
        const StepFigures &s = m_simulated;
        QVERIFY(s.settlingTime > 0.0);
        QVERIFY2(s.settlingTime > 0.20 && s.settlingTime < 0.40, qPrintable(QString::number(s.settlingTime)));
        QVERIFY2(s.overshootPercent > 2.0 && s.overshootPercent < 10.0,
                 qPrintable(QString::number(s.overshootPercent)));
        QVERIFY2(std::abs(s.steadyError) < 0.8, qPrintable(QString::number(s.steadyError)));
    }
};

QTEST_GUILESS_MAIN(TestAttitudeStep)
#include "tst_attitudestep.moc"
