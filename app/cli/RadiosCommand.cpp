#include "RadiosCommand.h"

#include "CliSupport.h"
#include "RunStoreArguments.h"

#include "radio/CrazyradioScanner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>

namespace swarm::cli {

namespace {

QJsonObject toJson(const radio::CrazyradioScan &scan)
{
    QJsonArray radios;
    int index = 0;
    for (const radio::CrazyradioInfo &r : scan.radios) {
        radios.append(QJsonObject{
            // The index radio://<index>/... URIs use: counted over dongles not in the bootloader.
            {QStringLiteral("index"), r.bootloader ? QJsonValue() : QJsonValue(index++)},
            {QStringLiteral("bus"), r.bus},
            {QStringLiteral("address"), r.address},
            {QStringLiteral("serial"), r.serial},
            {QStringLiteral("firmware"), r.firmware},
            {QStringLiteral("firmware_details"), r.firmwareDetails},
            {QStringLiteral("bootloader"), r.bootloader},
            {QStringLiteral("accessible"), r.accessible},
            {QStringLiteral("problem"), r.problem.isEmpty() ? QJsonValue() : QJsonValue(r.problem)},
        });
    }
    return QJsonObject{{QStringLiteral("radios"), radios},
                       {QStringLiteral("note"), scan.note.isEmpty() ? QJsonValue() : QJsonValue(scan.note)}};
}

void printTable(const radio::CrazyradioScan &scan)
{
    QTextStream out(stdout);
    if (scan.radios.empty()) {
        out << "no Crazyradio found";
        if (!scan.note.isEmpty())
            out << " (" << scan.note << ')';
        out << '\n';
        return;
    }
    int serialWidth = 6;
    for (const radio::CrazyradioInfo &r : scan.radios)
        serialWidth = std::max(serialWidth, static_cast<int>(r.serial.size()));
    out << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
               .arg(QStringLiteral("index"), 5)
               .arg(QStringLiteral("bus:addr"), -8)
               .arg(QStringLiteral("serial"), -serialWidth)
               .arg(QStringLiteral("firmware"), -30)
               .arg(QStringLiteral("usable"), -6)
               .arg(QStringLiteral("problem"));
    int index = 0;
    for (const radio::CrazyradioInfo &r : scan.radios) {
        const bool usable = r.accessible && r.problem.isEmpty();
        out << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
                   .arg(r.bootloader ? QStringLiteral("-") : QString::number(index++), 5)
                   .arg(QStringLiteral("%1:%2").arg(r.bus, 3, 10, QLatin1Char('0')).arg(r.address, 3, 10, QLatin1Char('0')), -8)
                   .arg(r.serial.isEmpty() ? QStringLiteral("?") : r.serial, -serialWidth)
                   .arg(r.firmwareDetails, -30)
                   .arg(usable ? QStringLiteral("yes") : QStringLiteral("no"), -6)
                   .arg(r.problem);
    }
}

} // namespace

int runRadios(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Lists the Crazyradio dongles on the USB buses: index (as in radio://<index>/...), bus and "
        "address, serial, firmware (bcdDevice) and what it lacks, and why a dongle cannot be used "
        "(permissions, in use, bootloader). No dongle is not an error."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the dongles as one JSON object."));
    parser.addOption(json);
    if (auto exit = parseArguments(parser, help, arguments))
        return *exit;

    auto scan = radio::scanCrazyradiosWithNote();
    if (!scan)
        return fail(scan.error().toString());
    if (parser.isSet(json))
        QTextStream(stdout) << QJsonDocument(toJson(scan.value())).toJson(QJsonDocument::Compact) << '\n';
    else
        printTable(scan.value());
    return 0;
}

} // namespace swarm::cli
