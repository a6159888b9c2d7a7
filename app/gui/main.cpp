// swarmstation: the operator's window on the simulated swarm (issue 5). This main only parses
// the command line, builds the session and the window, and runs the event loop.

#include "Screenshot.h"

#include "main/MainWindow.h"
#include "main/SessionController.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextStream>

#include <memory>

namespace {

int fail(const QString &why)
{
    QTextStream(stderr) << "swarmstation: " << why << '\n';
    return 1;
}

QCommandLineOption hidden(QCommandLineOption option)
{
    option.setFlags(QCommandLineOption::HiddenFromHelp);
    return option;
}

} // namespace

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("swarmstation"));
    QApplication::setApplicationDisplayName(QStringLiteral("SwarmStation"));
    QApplication::setApplicationVersion(QStringLiteral(SWARM_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Ground station for Crazyflie swarm formation flight. Opens on the built-in simulated swarm "
        "(4 drones, diamond, centralized MPC) unless --mission names another mission file."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption missionOption(QStringLiteral("mission"), QStringLiteral("Mission JSON file to fly (docs/missions.md)."),
        QStringLiteral("FILE"));
    const QCommandLineOption dbOption(QStringLiteral("db"),
        QStringLiteral("Run store file to record into. Default: %1").arg(swarm::ui::SessionController::defaultDatabasePath()),
        QStringLiteral("FILE"));
    // For scripts/screenshots: fly the script, grab the window after N seconds, quit.
    const QCommandLineOption screenshotOption = hidden({QStringLiteral("screenshot"), QStringLiteral("Save the window as PNG and quit."), QStringLiteral("FILE")});
    const QCommandLineOption afterOption = hidden({QStringLiteral("after"), QStringLiteral("Seconds before the screenshot."), QStringLiteral("SECONDS"), QStringLiteral("12")});
    const QCommandLineOption scriptOption = hidden({QStringLiteral("script"), QStringLiteral("Play the mission's script instead of waiting for the operator.")});
    const QCommandLineOption sizeOption = hidden({QStringLiteral("size"), QStringLiteral("Window size WIDTHxHEIGHT."), QStringLiteral("SIZE")});
    const QCommandLineOption tabOption = hidden({QStringLiteral("tab"), QStringLiteral("Workspace tab to show, by its title."), QStringLiteral("TITLE")});
    // For the checklist's screenshot: connect at the start (the swarm waits on the ground with its
    // pre-flight checklist), and grab one widget of the window by its objectName.
    const QCommandLineOption connectOption = hidden({QStringLiteral("connect"), QStringLiteral("Connect the swarm at the start.")});
    const QCommandLineOption grabOption = hidden({QStringLiteral("grab"), QStringLiteral("Screenshot only the window's widget of this objectName."), QStringLiteral("NAME")});
    parser.addOptions({missionOption, dbOption, screenshotOption, afterOption, scriptOption, sizeOption, tabOption, connectOption, grabOption});
    parser.process(app);
    if (!parser.positionalArguments().isEmpty())
        return fail(QStringLiteral("unexpected argument \"%1\"; try --help").arg(parser.positionalArguments().constFirst()));

    const bool screenshot = parser.isSet(screenshotOption);
    QTemporaryDir scratch;
    swarm::ui::SessionControllerOptions options;
    options.playScript = parser.isSet(scriptOption);
    options.databasePath = parser.value(dbOption);
    if (screenshot) {
        // A screenshot shows the first-start layout and leaves the user's settings and runs alone.
        if (!scratch.isValid())
            return fail(QStringLiteral("no temporary folder for the screenshot run"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, scratch.path());
        if (options.databasePath.isEmpty())
            options.databasePath = scratch.filePath(QStringLiteral("runs.db"));
    }

    swarm::mission::Mission mission = swarm::mission::Mission::builtInDefault();
    if (parser.isSet(missionOption)) {
        swarm::Result<swarm::mission::Mission> loaded = swarm::mission::Mission::fromJsonFile(parser.value(missionOption));
        if (!loaded)
            return fail(loaded.error().toString());
        mission = std::move(loaded).value();
    }

    swarm::ui::SessionController controller(options);
    if (swarm::Status started = controller.start(mission); !started)
        return fail(started.error().toString());
    swarm::ui::MainWindow window(controller);
    if (parser.isSet(sizeOption)) {
        const QStringList wh = parser.value(sizeOption).split(QLatin1Char('x'));
        const int w = wh.value(0).toInt(), h = wh.value(1).toInt();
        if (wh.size() != 2 || w < 200 || h < 200)
            return fail(QStringLiteral("--size: expected WIDTHxHEIGHT, e.g. 1280x800, got \"%1\"").arg(parser.value(sizeOption)));
        window.resize(w, h);
    }
    if (parser.isSet(tabOption)) {
        auto *workspace = window.findChild<QTabWidget *>(QStringLiteral("workspace"));
        QStringList titles;
        for (int i = 0; workspace && i < workspace->count(); ++i)
            titles << workspace->tabText(i);
        const auto index = static_cast<int>(titles.indexOf(parser.value(tabOption)));
        if (index < 0)
            return fail(QStringLiteral("--tab: no workspace tab \"%1\"; the tabs are: %2")
                            .arg(parser.value(tabOption), titles.join(QStringLiteral(", "))));
        workspace->setCurrentIndex(index);
    }
    window.show();
    if (parser.isSet(connectOption))
        controller.connectSwarm();
    QWidget *grabbed = &window;
    if (parser.isSet(grabOption)) {
        grabbed = window.findChild<QWidget *>(parser.value(grabOption));
        if (!grabbed)
            return fail(QStringLiteral("--grab: the window has no widget \"%1\"").arg(parser.value(grabOption)));
    }

    std::unique_ptr<swarm::gui::Screenshot> shot;
    if (screenshot) {
        bool ok = false;
        const double after = parser.value(afterOption).toDouble(&ok);
        if (!ok || after < 0.0)
            return fail(QStringLiteral("--after: expected seconds, got \"%1\"").arg(parser.value(afterOption)));
        shot = std::make_unique<swarm::gui::Screenshot>(window, *grabbed, parser.value(screenshotOption), after);
    }
    const int code = QApplication::exec();
    controller.stop(); // bounded: the engine thread joins, the run is finished in the store
    return code;
}
