#include "main/WindowSettings.h"

#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <QSettings>
#include <QSplitter>

namespace swarm::ui::windowSettings {

namespace {

// Bump when the docks or the splitter change, so an old saved layout is not forced on a new one.
constexpr int kLayoutVersion = 1;

const QString kGeometry = QStringLiteral("mainWindow/geometry");
const QString kState = QStringLiteral("mainWindow/state");
const QString kSplitter = QStringLiteral("mainWindow/splitter");
const QString kHeight = QStringLiteral("flight/takeOffHeight");

} // namespace

bool restore(QMainWindow &window, QSplitter &splitter)
{
    QSettings settings;
    const QByteArray geometry = settings.value(kGeometry).toByteArray();
    if (geometry.isEmpty() || !window.restoreGeometry(geometry))
        return false;
    window.restoreState(settings.value(kState).toByteArray(), kLayoutVersion);
    splitter.restoreState(settings.value(kSplitter).toByteArray());
    return true;
}

void save(const QMainWindow &window, const QSplitter &splitter)
{
    QSettings settings;
    settings.setValue(kGeometry, window.saveGeometry());
    settings.setValue(kState, window.saveState(kLayoutVersion));
    settings.setValue(kSplitter, splitter.saveState());
}

double takeOffHeight(double fallback)
{
    bool ok = false;
    const double h = QSettings().value(kHeight).toDouble(&ok);
    return ok && h > 0.0 ? h : fallback;
}

void saveTakeOffHeight(double metres)
{
    QSettings().setValue(kHeight, metres);
}

void applyFirstStartGeometry(QMainWindow &window)
{
    QSize size(1600, 1000);
    if (const QScreen *screen = window.screen() ? window.screen() : QGuiApplication::primaryScreen()) {
        const QRect available = screen->availableGeometry();
        size = size.boundedTo(available.size() * 0.9);
        window.resize(size);
        window.move(available.center() - QPoint(size.width() / 2, size.height() / 2));
        return;
    }
    window.resize(size);
}

} // namespace swarm::ui::windowSettings
