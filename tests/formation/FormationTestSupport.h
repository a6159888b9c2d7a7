#pragma once

// Helpers shared by the formation tests: point lists as test data, and vector comparisons with an
// absolute tolerance (QCOMPARE's relative fuzzy compare fails next to zero).

#include <Eigen/Core>
#include <QMetaType>
#include <QString>
#include <QtTest>

#include <cmath>
#include <limits>
#include <span>
#include <vector>

using Points = std::vector<Eigen::Vector3d>;
Q_DECLARE_METATYPE(Points)
Q_DECLARE_METATYPE(Eigen::Vector3d)

namespace formationtest {

inline QString show(const Eigen::Vector3d &v)
{
    return QStringLiteral("(%1, %2, %3)")
        .arg(v.x(), 0, 'g', 10)
        .arg(v.y(), 0, 'g', 10)
        .arg(v.z(), 0, 'g', 10);
}

inline double minimumPairwiseDistance(std::span<const Eigen::Vector3d> points)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (std::size_t j = i + 1; j < points.size(); ++j)
            best = std::min(best, (points[i] - points[j]).norm());
    }
    return best;
}

} // namespace formationtest

#define FORMATION_COMPARE_NEAR(actual, expected, tolerance)                                        \
    do {                                                                                           \
        const double formationActual_ = (actual);                                                  \
        const double formationExpected_ = (expected);                                              \
        QVERIFY2(std::abs(formationActual_ - formationExpected_) <= (tolerance),                   \
                 qPrintable(QStringLiteral("%1 = %2, expected %3")                                 \
                                .arg(QString::fromLatin1(#actual))                                 \
                                .arg(formationActual_, 0, 'g', 12)                                 \
                                .arg(formationExpected_, 0, 'g', 12)));                            \
    } while (false)

#define FORMATION_COMPARE_VEC(actual, expected, tolerance)                                         \
    do {                                                                                           \
        const Eigen::Vector3d formationActual_ = (actual);                                         \
        const Eigen::Vector3d formationExpected_ = (expected);                                     \
        QVERIFY2((formationActual_ - formationExpected_).norm() <= (tolerance),                    \
                 qPrintable(QStringLiteral("%1 = %2, expected %3")                                 \
                                .arg(QString::fromLatin1(#actual),                                 \
                                     formationtest::show(formationActual_),                        \
                                     formationtest::show(formationExpected_))));                   \
    } while (false)
