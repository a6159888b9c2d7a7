// Precompiled once per target (docs/building.md, "Build trees"): the Qt and Eigen headers that most
// translation units parse. Each group is taken only when the target's include path has it, so a
// target that does not link Eigen or Qt Widgets does not gain them.
#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#if __has_include(<Eigen/Core>)
#include <Eigen/Core>
#include <Eigen/Geometry>
#endif

#if __has_include(<QWidget>)
#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <QWidget>
#endif

#if __has_include(<QTest>)
#include <QTest>
#endif
