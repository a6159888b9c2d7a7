#include "main/RadioScanPanel.h"

#include "radio/CrazyradioScanner.h"

#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace swarm::ui {

namespace {

// Prefixed: the hardware setup dialog has its own table columns in this namespace.
enum RadioColumn { RadioIndex, RadioUsb, RadioSerial, RadioFirmware, RadioStatus, RadioColumnCount };

} // namespace

RadioScanPanel::RadioScanPanel(QWidget *parent) : QGroupBox(QStringLiteral("Radios (Crazyradio PA / 2.0)"), parent)
{
    setObjectName(QStringLiteral("radioScanPanel"));
    m_scan = new QPushButton(QStringLiteral("Scan"));
    m_scan->setObjectName(QStringLiteral("radioScanButton"));
    m_scan->setToolTip(QStringLiteral("List the Crazyradio dongles on this PC's USB ports."));
    m_result = new QLabel(QStringLiteral("Not scanned."));
    m_result->setObjectName(QStringLiteral("radioScanResult"));
    m_result->setWordWrap(true);
    m_table = new QTableWidget(0, RadioColumnCount);
    m_table->setObjectName(QStringLiteral("radioTable"));
    m_table->setHorizontalHeaderLabels({QStringLiteral("Index"), QStringLiteral("USB"), QStringLiteral("Serial"),
                                        QStringLiteral("Firmware"), QStringLiteral("Status")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setMaximumHeight(110);

    auto *row = new QHBoxLayout;
    row->addWidget(m_scan);
    row->addWidget(m_result, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(row);
    layout->addWidget(m_table);
    connect(m_scan, &QPushButton::clicked, this, &RadioScanPanel::scan);
}

void RadioScanPanel::scan()
{
    // Enumerating USB takes milliseconds: no thread needed.
    const Result<radio::CrazyradioScan> scan = radio::scanCrazyradiosWithNote();
    m_table->setRowCount(0);
    m_usable = 0;
    m_scanned = scan.ok();
    if (!scan) {
        m_result->setText(scan.error().toString());
        emit scanFinished();
        return;
    }
    const std::vector<radio::CrazyradioInfo> &radios = scan->radios;
    m_table->setRowCount(static_cast<int>(radios.size()));
    for (std::size_t i = 0; i < radios.size(); ++i) {
        const radio::CrazyradioInfo &r = radios[i];
        const int row = static_cast<int>(i);
        const bool usable = r.accessible && !r.bootloader && r.problem.isEmpty();
        m_usable += usable ? 1 : 0;
        m_table->setItem(row, RadioIndex, new QTableWidgetItem(QString::number(i)));
        m_table->setItem(row, RadioUsb, new QTableWidgetItem(QStringLiteral("bus %1, address %2").arg(r.bus).arg(r.address)));
        m_table->setItem(row, RadioSerial, new QTableWidgetItem(r.serial.isEmpty() ? QStringLiteral("–") : r.serial));
        m_table->setItem(row, RadioFirmware, new QTableWidgetItem(r.firmwareDetails.isEmpty() ? r.firmware : r.firmwareDetails));
        m_table->setItem(row, RadioStatus, new QTableWidgetItem(usable ? QStringLiteral("usable") : r.problem));
    }
    if (radios.empty())
        m_result->setText(scan->note.isEmpty() ? QStringLiteral("No Crazyradio found.")
                                               : QStringLiteral("No Crazyradio found (%1).").arg(scan->note));
    else
        m_result->setText(QStringLiteral("%1 found, %2 usable.").arg(radios.size()).arg(m_usable));
    emit scanFinished();
}

} // namespace swarm::ui
