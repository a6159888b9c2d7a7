// Shapes: slot coordinates of every built-in kind for a known case, minimum pairwise distance equal
// to the spacing, rotation / altitude / centre, custom slots, inadmissible counts and parameters.

#include "FormationTestSupport.h"

#include "formation/Shape.h"
#include "formation/ShapeLayout.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace swarm::formation;

namespace {

constexpr double kTol = 1e-12;
const double a = 1.0 / std::numbers::sqrt2; // half-diagonal of a unit square, wedge arm steps
const double r3 = std::sqrt(3.0) / 2.0;

} // namespace

class TestFormationShape : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void slotCoordinates_data();
    void slotCoordinates();
    void closestSlotsAreSpacingApart_data();
    void closestSlotsAreSpacingApart();
    void rotationAltitudeAndCentre();
    void customSlotsAreUsedAsGiven();
    void inadmissibleCountsAreRejected_data();
    void inadmissibleCountsAreRejected();
    void badParametersNameTheField_data();
    void badParametersNameTheField();
    void namesRoundTrip();
};

void TestFormationShape::slotCoordinates_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("count");
    QTest::addColumn<double>("spacing");
    QTest::addColumn<Points>("expected");

    auto row = [](const char *name, ShapeKind kind, int count, double spacing, Points expected) {
        QTest::newRow(name) << static_cast<int>(kind) << count << spacing << expected;
    };
    row("line-3", ShapeKind::Line, 3, 0.5, {{0, 0.5, 0}, {0, 0, 0}, {0, -0.5, 0}});
    row("column-3", ShapeKind::Column, 3, 0.5, {{0.5, 0, 0}, {0, 0, 0}, {-0.5, 0, 0}});
    row("square-4", ShapeKind::Square, 4, 1.0,
        {{0.5, 0.5, 0}, {0.5, -0.5, 0}, {-0.5, 0.5, 0}, {-0.5, -0.5, 0}});
    // Thesis diamond: front, right, left, back vertices, sides of 1 m.
    row("diamond-4", ShapeKind::Diamond, 4, 1.0, {{a, 0, 0}, {0, -a, 0}, {0, a, 0}, {-a, 0, 0}});
    // Apex at (0,0), arms (-a, +-a): centroid x = -2a/3.
    row("wedge-3", ShapeKind::Wedge, 3, 1.0, {{2 * a / 3, 0, 0}, {-a / 3, a, 0}, {-a / 3, -a, 0}});
    row("wedge-4", ShapeKind::Wedge, 4, 1.0,
        {{a, -a / 2, 0}, {0, a / 2, 0}, {0, -3 * a / 2, 0}, {-a, 3 * a / 2, 0}});
    row("v-3", ShapeKind::V, 3, 1.0, {{-2 * a / 3, 0, 0}, {a / 3, a, 0}, {a / 3, -a, 0}});
    row("circle-4", ShapeKind::Circle, 4, 1.0, {{a, 0, 0}, {0, a, 0}, {-a, 0, 0}, {0, -a, 0}});
    row("circle-6", ShapeKind::Circle, 6, 1.0,
        {{1, 0, 0}, {0.5, r3, 0}, {-0.5, r3, 0}, {-1, 0, 0}, {-0.5, -r3, 0}, {0.5, -r3, 0}});
    // 3 columns; the short back row of 2 is centred; centroid x = -0.4.
    row("grid-5", ShapeKind::Grid, 5, 1.0,
        {{0.4, 1, 0}, {0.4, 0, 0}, {0.4, -1, 0}, {-0.6, 0.5, 0}, {-0.6, -0.5, 0}});
    row("grid-3", ShapeKind::Grid, 3, 1.0,
        {{1.0 / 3, 0.5, 0}, {1.0 / 3, -0.5, 0}, {-2.0 / 3, 0, 0}});
    row("line-1", ShapeKind::Line, 1, 0.5, {{0, 0, 0}});
}

void TestFormationShape::slotCoordinates()
{
    QFETCH(int, kind);
    QFETCH(int, count);
    QFETCH(double, spacing);
    QFETCH(Points, expected);

    const Shape shape = Shape::builtIn(static_cast<ShapeKind>(kind), spacing);
    const auto offsets = shape.slotOffsets(count);
    QVERIFY2(offsets.ok(), qPrintable(offsets.ok() ? QString() : offsets.error().toString()));
    QCOMPARE(offsets->size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        FORMATION_COMPARE_VEC((*offsets)[i], expected[i], kTol);
}

void TestFormationShape::closestSlotsAreSpacingApart_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("count");
    const std::vector<std::pair<ShapeKind, std::vector<int>>> cases{
        {ShapeKind::Line, {2, 3, 7}},       {ShapeKind::Column, {2, 5}},
        {ShapeKind::Square, {4, 9, 16}},    {ShapeKind::Diamond, {4, 9, 25}},
        {ShapeKind::Wedge, {3, 4, 5, 8}},   {ShapeKind::V, {3, 6, 7}},
        {ShapeKind::Circle, {2, 3, 5, 12}}, {ShapeKind::Grid, {2, 3, 5, 7, 10, 13}},
    };
    for (const auto &[kind, counts] : cases) {
        for (const int count : counts) {
            QTest::addRow("%s-%d", qPrintable(shapeKindName(kind)), count)
                << static_cast<int>(kind) << count;
        }
    }
}

void TestFormationShape::closestSlotsAreSpacingApart()
{
    QFETCH(int, kind);
    QFETCH(int, count);
    const double spacing = 0.7;
    const auto offsets = Shape::builtIn(static_cast<ShapeKind>(kind), spacing).slotOffsets(count);
    QVERIFY(offsets.ok());
    QCOMPARE(static_cast<int>(offsets->size()), count);
    FORMATION_COMPARE_NEAR(formationtest::minimumPairwiseDistance(*offsets), spacing, 1e-12);
    // The reference point of a built-in shape is the centroid of its slots.
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &offset : *offsets)
        centroid += offset;
    FORMATION_COMPARE_VEC(centroid / count, Eigen::Vector3d::Zero(), 1e-12);
}

void TestFormationShape::rotationAltitudeAndCentre()
{
    Shape shape = Shape::builtIn(ShapeKind::Line, 1.0);
    shape.rotation = std::numbers::pi / 2; // the line's left end (0, 0.5) turns to (-0.5, 0)
    shape.altitude = 1.5;
    shape.centre = {2.0, -1.0};
    const auto offsets = shape.slotOffsets(2);
    QVERIFY(offsets.ok());
    FORMATION_COMPARE_VEC((*offsets)[0], Eigen::Vector3d(-0.5, 0, 0), kTol);
    FORMATION_COMPARE_VEC((*offsets)[1], Eigen::Vector3d(0.5, 0, 0), kTol);
    FORMATION_COMPARE_VEC(shape.referencePoint(), Eigen::Vector3d(2.0, -1.0, 1.5), 0.0);
    const auto positions = shape.slotPositions(2);
    QVERIFY(positions.ok());
    FORMATION_COMPARE_VEC((*positions)[0], Eigen::Vector3d(1.5, -1.0, 1.5), kTol);
    FORMATION_COMPARE_VEC((*positions)[1], Eigen::Vector3d(2.5, -1.0, 1.5), kTol);

    // A diamond turned by 30 deg keeps its spacing and turns its front vertex to 30 deg.
    Shape diamond = Shape::builtIn(ShapeKind::Diamond, 0.5);
    diamond.rotation = std::numbers::pi / 6;
    const auto turned = diamond.slotOffsets(4);
    QVERIFY(turned.ok());
    const double front = 0.5 * a;
    FORMATION_COMPARE_VEC((*turned)[0], Eigen::Vector3d(front * r3, front * 0.5, 0), kTol);
    FORMATION_COMPARE_NEAR(formationtest::minimumPairwiseDistance(*turned), 0.5, kTol);
}

void TestFormationShape::customSlotsAreUsedAsGiven()
{
    Shape shape = Shape::custom({{1, 0, 0}, {0, 2, 0.5}, {-1, -1, 0}});
    shape.rotation = std::numbers::pi; // half a turn: (x, y) -> (-x, -y), z unchanged
    shape.altitude = 2.0;
    const auto positions = shape.slotPositions(3);
    QVERIFY(positions.ok());
    FORMATION_COMPARE_VEC((*positions)[0], Eigen::Vector3d(-1, 0, 2), kTol);
    FORMATION_COMPARE_VEC((*positions)[1], Eigen::Vector3d(0, -2, 2.5), kTol);
    FORMATION_COMPARE_VEC((*positions)[2], Eigen::Vector3d(1, 1, 2), kTol);

    const auto wrongCount = shape.slotOffsets(4);
    QVERIFY(!wrongCount.ok());
    QCOMPARE(wrongCount.error().where, QStringLiteral("formation.slots"));
    QVERIFY(wrongCount.error().what.contains(QStringLiteral("3 slots")));
    QVERIFY(wrongCount.error().what.contains(QStringLiteral("4 drones")));
}

void TestFormationShape::inadmissibleCountsAreRejected_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("count");
    QTest::addColumn<QString>("admitted");
    QTest::newRow("diamond-3") << static_cast<int>(ShapeKind::Diamond) << 3
                               << QStringLiteral("k*k");
    QTest::newRow("diamond-5") << static_cast<int>(ShapeKind::Diamond) << 5
                               << QStringLiteral("k*k");
    QTest::newRow("square-6") << static_cast<int>(ShapeKind::Square) << 6 << QStringLiteral("k*k");
    QTest::newRow("square-1") << static_cast<int>(ShapeKind::Square) << 1 << QStringLiteral("k*k");
    QTest::newRow("circle-1") << static_cast<int>(ShapeKind::Circle) << 1
                              << QStringLiteral("n >= 2");
    QTest::newRow("wedge-2") << static_cast<int>(ShapeKind::Wedge) << 2 << QStringLiteral("n >= 3");
    QTest::newRow("v-2") << static_cast<int>(ShapeKind::V) << 2 << QStringLiteral("n >= 3");
    QTest::newRow("grid-0") << static_cast<int>(ShapeKind::Grid) << 0
                            << QStringLiteral("no drones");
}

void TestFormationShape::inadmissibleCountsAreRejected()
{
    QFETCH(int, kind);
    QFETCH(int, count);
    QFETCH(QString, admitted);
    QVERIFY(!ShapeLayout::admits(static_cast<ShapeKind>(kind), count));
    const auto offsets = Shape::builtIn(static_cast<ShapeKind>(kind), 0.5).slotOffsets(count);
    QVERIFY(!offsets.ok());
    QCOMPARE(offsets.error().where, QStringLiteral("formation.shape"));
    QVERIFY2(offsets.error().what.contains(admitted), qPrintable(offsets.error().what));
    if (count > 0) {
        QVERIFY2(offsets.error().what.contains(QStringLiteral("the swarm has %1").arg(count)),
                 qPrintable(offsets.error().what));
    }
}

void TestFormationShape::badParametersNameTheField_data()
{
    QTest::addColumn<QString>("field");
    QTest::addColumn<double>("value");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QTest::newRow("spacing-zero") << QStringLiteral("spacing") << 0.0;
    QTest::newRow("spacing-negative") << QStringLiteral("spacing") << -0.5;
    QTest::newRow("spacing-nan") << QStringLiteral("spacing") << nan;
    QTest::newRow("rotation-inf") << QStringLiteral("rotation") << inf;
    QTest::newRow("altitude-nan") << QStringLiteral("altitude") << nan;
    QTest::newRow("centre-nan") << QStringLiteral("centre") << nan;
}

void TestFormationShape::badParametersNameTheField()
{
    QFETCH(QString, field);
    QFETCH(double, value);
    Shape shape = Shape::builtIn(ShapeKind::Square, 0.5);
    if (field == QLatin1String("spacing"))
        shape.spacing = value;
    else if (field == QLatin1String("rotation"))
        shape.rotation = value;
    else if (field == QLatin1String("altitude"))
        shape.altitude = value;
    else
        shape.centre.y() = value;
    const auto offsets = shape.slotOffsets(4, QStringLiteral("mission.formations[1]"));
    QVERIFY(!offsets.ok());
    QCOMPARE(offsets.error().where, QStringLiteral("mission.formations[1].") + field);
}

void TestFormationShape::namesRoundTrip()
{
    for (const ShapeKind kind :
         {ShapeKind::Line, ShapeKind::Column, ShapeKind::Diamond, ShapeKind::Square,
          ShapeKind::Wedge, ShapeKind::V, ShapeKind::Circle, ShapeKind::Grid, ShapeKind::Custom}) {
        QCOMPARE(shapeKindFromName(shapeKindName(kind)), std::optional<ShapeKind>(kind));
    }
    QCOMPARE(shapeKindFromName(QStringLiteral(" Diamond ")),
             std::optional<ShapeKind>(ShapeKind::Diamond));
    QVERIFY(!shapeKindFromName(QStringLiteral("pyramid")).has_value());
}

QTEST_GUILESS_MAIN(TestFormationShape)
#include "tst_formation_shape.moc"
