// TrajectoryShareStore and PredictedTrajectory (the decentralized MPC's share model,
// docs/controller.md "Decentralized MPC"): the share a receiver gets is the one published
// 1 + shareDelay ticks earlier; losses are drawn per (tick, sender, receiver) from the seed, so
// they repeat with the seed and do not depend on the order of the queries; a lost share is the
// last received one, read at the receiver's times and extrapolated along its end velocity.

#include "control/PredictedTrajectory.h"
#include "control/TrajectoryShareStore.h"

#include <QTest>

#include <vector>

using namespace swarm;
using namespace swarm::control;

namespace {

constexpr double kTick = 0.01;

TrajectoryShareStore makeStore(int drones, int delay, double loss, std::uint64_t seed = 1)
{
    DecentralizedMpcSettings settings;
    settings.shareDelay = delay;
    settings.shareLoss = loss;
    settings.shareLossSeed = seed;
    Result<TrajectoryShareStore> created = TrajectoryShareStore::create(drones, 21, settings);
    if (!created)
        qFatal("TrajectoryShareStore::create failed: %s", qPrintable(created.error().toString()));
    return std::move(created).value();
}

/// Sender s's share of tick k: x = s + k (so the tick is readable from the first point), 21
/// points 50 ms apart moving at 1 m/s along y.
void publish(TrajectoryShareStore &store, int sender, std::int64_t tick)
{
    PredictedTrajectory &share = store.outbox(sender, tick);
    share.beginGrid(kTick * static_cast<double>(tick), 0.05, 21);
    for (int k = 0; k < 21; ++k) {
        const double p[3] = {static_cast<double>(sender + tick), 0.05 * k, 1.0};
        share.setPoint(k, p);
    }
    const double v[3] = {0.0, 1.0, 0.0};
    share.setEndVelocity(v);
}

/// Which tick's share the receiver holds (-1: none).
std::int64_t heldTick(const TrajectoryShareStore::Delivery &d, int sender)
{
    return d.share ? static_cast<std::int64_t>(d.share->position(d.share->stamp()).x()) - sender : -1;
}

/// Delivered (1), lost (0) or nothing due (-1) for every (tick, receiver, sender) of 3 drones
/// over 200 ticks, visiting the receivers in the given order.
std::vector<int> lossPattern(std::uint64_t seed, const std::vector<int> &receiverOrder)
{
    TrajectoryShareStore store = makeStore(3, 0, 0.5, seed);
    std::vector<int> pattern(200 * 9, -2);
    for (std::int64_t k = 0; k < 200; ++k) {
        for (int r : receiverOrder)
            for (int s = 0; s < 3; ++s) {
                if (s == r)
                    continue;
                const TrajectoryShareStore::Delivery d = store.receive(r, s, k);
                pattern[static_cast<std::size_t>(k * 9 + r * 3 + s)] = d.delivered ? 1 : (d.lost ? 0 : -1);
            }
        for (int s = 0; s < 3; ++s)
            publish(store, s, k);
    }
    return pattern;
}

} // namespace

class TestTrajectoryShareStore : public QObject
{
    Q_OBJECT

private slots:
    void deliversTheShareOfOnePlusDelayTicksAgo_data()
    {
        QTest::addColumn<int>("delay");
        QTest::newRow("no delay: the previous tick's") << 0;
        QTest::newRow("3 ticks delay") << 3;
    }

    void deliversTheShareOfOnePlusDelayTicksAgo()
    {
        QFETCH(int, delay);
        TrajectoryShareStore store = makeStore(2, delay, 0.0);
        for (std::int64_t k = 0; k < 20; ++k) {
            const TrajectoryShareStore::Delivery d = store.receive(0, 1, k);
            const std::int64_t due = k - 1 - delay;
            QCOMPARE(d.delivered, due >= 0);
            QVERIFY(!d.lost);
            QCOMPARE(heldTick(d, 1), due >= 0 ? due : -1);
            publish(store, 0, k);
            publish(store, 1, k);
        }
    }

    void lossesRepeatWithTheSeedWhateverTheOrder()
    {
        const std::vector<int> forward = lossPattern(42, {0, 1, 2});
        QCOMPARE(lossPattern(42, {2, 0, 1}), forward);
        QVERIFY(lossPattern(43, {0, 1, 2}) != forward);
        int lost = 0, due = 0;
        for (int v : forward) {
            due += v >= 0 ? 1 : 0;
            lost += v == 0 ? 1 : 0;
        }
        QCOMPARE(due, 199 * 6);
        // 1194 Bernoulli(0.5) draws: 4 standard deviations are 69.
        QVERIFY2(std::abs(lost - due / 2) < 69, qPrintable(QString::number(lost)));
    }

    void drawIsUniform()
    {
        // 20 bins of 20000 draws over ticks, senders and receivers: each bin within 5 sigma.
        std::vector<int> bins(20, 0);
        for (int k = 0; k < 1000; ++k)
            for (int s = 0; s < 5; ++s)
                for (int r = 0; r < 4; ++r) {
                    const double u = TrajectoryShareStore::lossDraw(9, k, s, r);
                    QVERIFY(u >= 0.0 && u < 1.0);
                    ++bins[static_cast<std::size_t>(u * 20.0)];
                }
        for (int b : bins)
            QVERIFY2(std::abs(b - 1000) < 5 * 31, qPrintable(QString::number(b)));
    }

    void lostShareIsTheLastReceivedOne()
    {
        // Loss 0.5: after a loss the receiver holds the share of the last delivery, older by the
        // ticks lost since.
        TrajectoryShareStore store = makeStore(2, 0, 0.5, 5);
        std::int64_t lastDelivered = -1;
        int lossesWithAShare = 0;
        for (std::int64_t k = 0; k < 100; ++k) {
            const TrajectoryShareStore::Delivery d = store.receive(0, 1, k);
            if (d.delivered)
                lastDelivered = k - 1;
            if (d.lost && lastDelivered >= 0)
                ++lossesWithAShare;
            QCOMPARE(heldTick(d, 1), lastDelivered);
            publish(store, 0, k);
            publish(store, 1, k);
        }
        QVERIFY(lossesWithAShare > 20);
        TrajectoryShareStore never = makeStore(2, 0, 1.0); // every delivery lost
        publish(never, 1, 0);
        const TrajectoryShareStore::Delivery d = never.receive(0, 1, 1);
        QVERIFY(d.lost && !d.delivered && !d.share); // lost before any share arrived: none held
    }

    void heldShareExpires()
    {
        // A sender that stops sharing: its last share is used for kExtrapolatedTicks more ticks,
        // then the neighbour falls back to its measured state.
        TrajectoryShareStore store = makeStore(2, 0, 0.0);
        publish(store, 1, 0);
        QCOMPARE(heldTick(store.receive(0, 1, 1), 1), 0);
        for (std::int64_t k = 2; k <= 1 + TrajectoryShareStore::kExtrapolatedTicks; ++k) {
            const TrajectoryShareStore::Delivery held = store.receive(0, 1, k);
            QVERIFY(!held.delivered && !held.lost);
            QCOMPARE(heldTick(held, 1), 0);
        }
        QVERIFY(!store.receive(0, 1, 2 + TrajectoryShareStore::kExtrapolatedTicks).share);
    }

    void readAtTheReceiversTimes()
    {
        PredictedTrajectory share(21);
        share.beginGrid(0.0, 0.05, 21);
        for (int k = 0; k < 21; ++k) {
            const double p[3] = {0.0, 0.05 * k, 1.0};
            share.setPoint(k, p);
        }
        const double v[3] = {0.5, 1.0, 0.0};
        share.setEndVelocity(v);
        QVERIFY((share.position(0.025) - Eigen::Vector3d(0.0, 0.025, 1.0)).norm() < 1e-15); // inside the grid
        QVERIFY((share.position(1.0) - Eigen::Vector3d(0.0, 1.0, 1.0)).norm() < 1e-15);     // its last point
        QVERIFY((share.position(1.2) - Eigen::Vector3d(0.1, 1.2, 1.0)).norm() < 1e-15);     // beyond: end velocity
        QVERIFY((share.position(-0.5) - Eigen::Vector3d(0.0, 0.0, 1.0)).norm() < 1e-15);    // before: first point
    }

    void resetForgetsEveryShare()
    {
        TrajectoryShareStore store = makeStore(2, 0, 0.0);
        publish(store, 1, 0);
        QCOMPARE(heldTick(store.receive(0, 1, 1), 1), 0);
        publish(store, 1, 1);
        store.reset(2);
        const TrajectoryShareStore::Delivery d = store.receive(0, 1, 2);
        QVERIFY(!d.delivered && !d.lost && !d.share);
    }

    void validation()
    {
        DecentralizedMpcSettings s;
        QVERIFY(s.validate().ok());
        struct Case { const char *field; DecentralizedMpcSettings settings; };
        std::vector<Case> cases;
        s = {}; s.sensingRadius = 0.0; cases.push_back({"sensingRadius", s});
        s = {}; s.sensingRadius = std::numeric_limits<double>::infinity(); cases.push_back({"sensingRadius", s});
        s = {}; s.shareDelay = -1; cases.push_back({"shareDelay", s});
        s = {}; s.shareDelay = DecentralizedMpcSettings::kMaxShareDelay + 1; cases.push_back({"shareDelay", s});
        s = {}; s.shareLoss = 1.5; cases.push_back({"shareLoss", s});
        s = {}; s.shareLoss = std::nan(""); cases.push_back({"shareLoss", s});
        s = {}; s.workers = -1; cases.push_back({"workers", s});
        s = {}; s.maxNeighbours = -1; cases.push_back({"maxNeighbours", s});
        for (const Case &c : cases) {
            const Status v = c.settings.validate();
            QVERIFY(!v.ok());
            QCOMPARE(v.error().where, QStringLiteral("DecentralizedMpcSettings.") + QLatin1String(c.field));
        }
    }
};

QTEST_GUILESS_MAIN(TestTrajectoryShareStore)
#include "tst_trajectorysharestore.moc"
