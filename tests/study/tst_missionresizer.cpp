// study::MissionResizer on the study missions: the drones it makes (names, rigid bodies, radio
// addresses, at most 7 per dongle), where they stand, the geofence holding the starts and the
// slots, and the counts a shape refuses skipped with the reason (docs/study.md, Resizing).

#include "mission/Mission.h"
#include "study/MissionResizer.h"

#include <QDir>
#include <QTest>

#include <map>
#include <set>

using namespace swarm;

namespace {

mission::Mission studyMission(const QString &file)
{
    const QByteArray env = qgetenv("SWARM_RESOURCE_DIR");
    const QString dir = env.isEmpty() ? QStringLiteral(SWARM_TEST_RESOURCE_DIR) : QString::fromLocal8Bit(env);
    auto loaded = mission::Mission::fromJsonFile(QDir(dir).filePath(QStringLiteral("missions/") + file));
    if (!loaded)
        qFatal("%s", qPrintable(loaded.error().toString()));
    return loaded.value();
}

} // namespace

class TestMissionResizer : public QObject
{
    Q_OBJECT

private slots:
    void makesTheDronesOfTheCount_data();
    void makesTheDronesOfTheCount();
    void refusedCountsAreSkippedWithTheReason();
};

void TestMissionResizer::makesTheDronesOfTheCount_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("drones");
    QTest::addColumn<double>("spacing"); ///< m between neighbouring starts
    QTest::newRow("line to diamond, 16") << QStringLiteral("study-line-to-diamond.json") << 16 << 0.5;
    QTest::newRow("grid 5x5, 50") << QStringLiteral("study-grid-5x5.json") << 50 << 0.5;
    QTest::newRow("wedge, 9") << QStringLiteral("study-wedge-leader.json") << 9 << 0.5;
}

void TestMissionResizer::makesTheDronesOfTheCount()
{
    QFETCH(QString, file);
    QFETCH(int, drones);
    QFETCH(double, spacing);
    const mission::Mission source = studyMission(file);
    const study::ResizedMission resized = study::MissionResizer::resize(source, drones);
    QVERIFY2(resized.mission, qPrintable(resized.skipped));
    const mission::Mission &m = *resized.mission;
    QCOMPARE(static_cast<int>(m.drones.size()), drones);
    QVERIFY2(m.validate(file), qPrintable(m.validate(file) ? QString() : m.validate(file).error().toString()));

    std::set<QString> names;
    std::set<int> bodies;
    std::map<int, int> perDongle;
    std::set<std::pair<int, int>> addresses; // (dongle, last address byte)
    double closest = 1e9;
    for (std::size_t i = 0; i < m.drones.size(); ++i) {
        const mission::DroneEntry &d = m.drones[i];
        names.insert(d.name);
        bodies.insert(d.rigidBodyId);
        ++perDongle[d.uri.dongleIndex];
        addresses.insert({d.uri.dongleIndex, d.uri.lastAddressByte()});
        QCOMPARE(d.initialPosition.z(), 0.0);
        QCOMPARE(d.uri.channel, source.drones.front().uri.channel);
        QVERIFY2(m.safety.geofence.contains(d.initialPosition), qPrintable(d.name));
        for (std::size_t j = 0; j < i; ++j)
            closest = std::min(closest, (d.initialPosition - m.drones[j].initialPosition).norm());
    }
    QCOMPARE(static_cast<int>(names.size()), drones);
    QCOMPARE(static_cast<int>(bodies.size()), drones);
    QCOMPARE(static_cast<int>(addresses.size()), drones);
    QVERIFY(names.count(QStringLiteral("cf1")) && names.count(QStringLiteral("cf%1").arg(drones)));
    QCOMPARE(*bodies.begin(), 1);
    QCOMPARE(*bodies.rbegin(), drones);
    for (const auto &[dongle, count] : perDongle)
        QVERIFY2(count <= study::MissionResizer::kDronesPerDongle,
                 qPrintable(QStringLiteral("dongle %1: %2 drones").arg(dongle).arg(count)));
    QCOMPARE(static_cast<int>(perDongle.size()), (drones + 6) / 7);
    QVERIFY2(std::abs(closest - spacing) < 1e-9, qPrintable(QStringLiteral("closest starts %1 m apart").arg(closest)));

    // Every slot the formation flies, at its reference point, is inside the fence with room.
    const auto flown = m.formation.shape.slotPositions(drones);
    QVERIFY(flown);
    for (const Eigen::Vector3d &slot : flown.value()) {
        const Eigen::Vector3d margin = Eigen::Vector3d::Constant(study::MissionResizer::kFenceMargin - 1e-9);
        QVERIFY(m.safety.geofence.contains(slot - margin) && m.safety.geofence.contains(slot + margin));
    }
}

void TestMissionResizer::refusedCountsAreSkippedWithTheReason()
{
    const study::ResizedMission diamond =
        study::MissionResizer::resize(studyMission(QStringLiteral("study-line-to-diamond.json")), 50);
    QVERIFY(!diamond.mission);
    QVERIFY2(diamond.skipped.contains(QStringLiteral("formation.shape diamond"))
                 && diamond.skipped.contains(QStringLiteral("50")),
             qPrintable(diamond.skipped));
    const study::ResizedMission square =
        study::MissionResizer::resize(studyMission(QStringLiteral("square-diamond-crossing.json")), 10);
    QVERIFY(!square.mission);
    QVERIFY2(square.skipped.contains(QStringLiteral("study.start.shape square")), qPrintable(square.skipped));
    // Without a study block a mission flies only at its own size.
    const mission::Mission fixed = studyMission(QStringLiteral("default.json"));
    QVERIFY(study::MissionResizer::resize(fixed, 4).mission);
    const study::ResizedMission other = study::MissionResizer::resize(fixed, 9);
    QVERIFY(!other.mission);
    QVERIFY2(other.skipped.contains(QStringLiteral("no study block")), qPrintable(other.skipped));
}

QTEST_GUILESS_MAIN(TestMissionResizer)
#include "tst_missionresizer.moc"
