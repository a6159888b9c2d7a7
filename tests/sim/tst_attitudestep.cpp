#include "SimFixture.h"

#include <QtTest>

#include <cmath>

using namespace swarm;
using namespace swarm::testsupport;

/// A 10° roll step sent as RPYT bytes over the simulated radio to a hovering drone: the response
/// of the onboard cascade (thesis table 2 gains) with motor lag, sensor noise, radio latency and
/// loss. Figures measured and documented in docs/simulation.md §"Attitude step".
class TestAttitudeStep : public QObject
{
    Q_OBJECT

private slots:
    void rollStepSettles()
    {
        ClosedLoop loop(lineOfDrones(1));
        loop.runUntil(3.0); // take off and settle at 1 m
        const double stepTime = loop.world.time();
        loop.controller.setRollOverride(0, 10.0);

        constexpr double kRadToDeg = 180.0 / M_PI;
        double peak = 0.0, settledAt = -1.0;
        std::vector<double> tail;
        loop.runUntil(stepTime + 1.5, [&](double t) {
            const double roll = loop.world.drone(0).state().body.euler.x() * kRadToDeg;
            peak = std::max(peak, roll);
            const bool inBand = std::abs(roll - 10.0) <= 1.0;
            if (!inBand)
                settledAt = -1.0;
            else if (settledAt < 0.0)
                settledAt = t;
            if (t > stepTime + 1.0)
                tail.push_back(roll);
        });
        double mean = 0.0;
        for (double r : tail)
            mean += r;
        mean /= static_cast<double>(tail.size());
        const double settlingTime = settledAt - stepTime;
        const double overshoot = (peak - 10.0) / 10.0 * 100.0;
        const double steadyError = mean - 10.0;
        qInfo("roll step: settling %.3f s (1 deg band), overshoot %.1f %%, steady error %.3f deg",
            settlingTime, overshoot, steadyError);

        QVERIFY(settledAt > 0.0);
        // Measured (seed 1): settling 0.31 s, overshoot 5.7 %, steady error +0.5 deg (the rate
        // loop's integral bleeding off); bounds leave room for noise, not for a changed model.
        QVERIFY2(settlingTime > 0.20 && settlingTime < 0.40, qPrintable(QString::number(settlingTime)));
        QVERIFY2(overshoot > 2.0 && overshoot < 10.0, qPrintable(QString::number(overshoot)));
        QVERIFY2(std::abs(steadyError) < 0.8, qPrintable(QString::number(steadyError)));
    }
};

QTEST_GUILESS_MAIN(TestAttitudeStep)
#include "tst_attitudestep.moc"
