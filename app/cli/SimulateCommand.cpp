#include "SimulateCommand.h"

#include "CliSupport.h"
#include "HeadlessFlight.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

#include <unistd.h>

namespace swarm::cli {

namespace {

void printSummary(const QJsonObject &r)
{
    QTextStream out(stdout);
    out << QStringLiteral("Simulated %1 s of flight in %2 s of wall time (seed %3).\n")
               .arg(r[QStringLiteral("simulated_s")].toDouble(), 0, 'f', 1)
               .arg(r[QStringLiteral("wall_s")].toDouble(), 0, 'f', 2)
               .arg(r[QStringLiteral("seed")].toInteger());
    for (const QJsonValue &p : r[QStringLiteral("phases")].toArray())
        out << QStringLiteral("  %1 until t = %2 s\n").arg(p[QStringLiteral("phase")].toString(), -9).arg(p[QStringLiteral("until_s")].toDouble());
    const QJsonObject c = r[QStringLiteral("controller")].toObject();
    out << QStringLiteral("  C/GMRES: median %1 us per update, %2 rejected steps; closest two drones came %3 m\n")
               .arg(c[QStringLiteral("median_solve_us")].toDouble(), 0, 'f', 1)
               .arg(c[QStringLiteral("rejected_steps")].toInteger())
               .arg(c[QStringLiteral("min_pair_distance_m")].toDouble(), 0, 'f', 3);
    out << QStringLiteral("  %1 %2 %3 %4 %5 %6 %7\n")
               .arg(QStringLiteral("drone"), -6).arg(QStringLiteral("slot mean"), 11).arg(QStringLiteral("slot max"), 10)
               .arg(QStringLiteral("battery"), 8).arg(QStringLiteral("link"), 6).arg(QStringLiteral("landed"), 7)
               .arg(QStringLiteral("supervisor"));
    for (const QJsonValue &d : r[QStringLiteral("drones")].toArray()) {
        out << QStringLiteral("  %1 %2 %3 %4 %5 %6 %7\n")
                   .arg(d[QStringLiteral("name")].toString(), -6)
                   .arg(QStringLiteral("%1 mm").arg(d[QStringLiteral("formation_mean_error_m")].toDouble() * 1000, 0, 'f', 1), 11)
                   .arg(QStringLiteral("%1 mm").arg(d[QStringLiteral("formation_max_error_m")].toDouble() * 1000, 0, 'f', 1), 10)
                   .arg(QStringLiteral("%1 V").arg(d[QStringLiteral("battery_v")].toDouble(), 0, 'f', 2), 8)
                   .arg(QStringLiteral("%1 %").arg(d[QStringLiteral("link_quality_pct")].toDouble(), 0, 'f', 0), 6)
                   .arg(d[QStringLiteral("landed")].toBool() ? QStringLiteral("yes") : QStringLiteral("NO"), 7)
                   .arg(d[QStringLiteral("supervisor")].toString());
    }
    out << "  (slot errors during the figure-eight, true positions against the formation references)\n";
    out << (r[QStringLiteral("all_landed")].toBool() ? "Every drone took off, flew the formation and landed.\n"
                                                     : "NOT every drone landed: see the table.\n");
}

} // namespace

int runSimulate(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Flies the built-in simulated swarm: take off to 1 m, into a diamond under the MPC, one "
        "figure-eight in formation, land; prints per-drone results."));
    parser.addHelpOption();
    const QCommandLineOption drones(QStringLiteral("drones"), QStringLiteral("Number of drones, 1-64."), QStringLiteral("N"), QStringLiteral("4"));
    const QCommandLineOption seconds(QStringLiteral("seconds"), QStringLiteral("Duration of the figure-eight lap in seconds, 5-600."), QStringLiteral("S"), QStringLiteral("20"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed of the simulation."), QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the result as one JSON object."));
    parser.addOptions({drones, seconds, seed, json});
    parser.process(arguments);

    swarm::app::HeadlessFlightOptions options;
    bool ok = false;
    options.drones = parser.value(drones).toInt(&ok);
    if (!ok || options.drones < 1 || options.drones > 64)
        return fail(QStringLiteral("--drones: expected a whole number 1-64, got \"%1\"").arg(parser.value(drones)));
    options.figureEightSeconds = parser.value(seconds).toDouble(&ok);
    if (!ok || !(options.figureEightSeconds >= 5.0) || options.figureEightSeconds > 600.0)
        return fail(QStringLiteral("--seconds: expected a number in [5, 600], got \"%1\"").arg(parser.value(seconds)));
    options.seed = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return fail(QStringLiteral("--seed: expected a whole number, got \"%1\"").arg(parser.value(seed)));

    const bool asJson = parser.isSet(json);
    const bool terminal = !asJson && isatty(STDERR_FILENO);
    int shown = -1;
    const QJsonObject result = swarm::app::flyHeadless(options, [&](double p) {
        const int percent = static_cast<int>(p * 100.0);
        if (!terminal || percent == shown)
            return;
        shown = percent;
        QTextStream(stderr) << QStringLiteral("\r[%1%2] %3 %")
                                   .arg(QString(percent / 5, QLatin1Char('#')), QString(20 - percent / 5, QLatin1Char(' ')))
                                   .arg(percent, 3)
                            << (percent >= 100 ? "\n" : "");
    });
    if (asJson)
        QTextStream(stdout) << QJsonDocument(result).toJson(QJsonDocument::Compact) << '\n';
    else
        printSummary(result);
    return result[QStringLiteral("all_landed")].toBool() ? 0 : 1;
}

} // namespace swarm::cli
