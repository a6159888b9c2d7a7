#include "plots/PlotControls.h"

#include "style/DroneStyle.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace swarm::ui {

namespace {

QIcon swatch(const QColor &colour)
{
    QPixmap p(14, 14);
    p.fill(colour);
    return QIcon(p);
}

/// A list exactly as tall as its rows, so the panel (which scrolls as a whole, LivePlots) needs
/// no nested scrolling for the usual 4 to 10 drones and every series; and as wide as its
/// widest row, not QAbstractScrollArea's default 256 px, which a small tab cannot spare.
void fitList(QListWidget *list)
{
    const int rows = std::max(1, list->count());
    const int row = list->sizeHintForRow(0) > 0 ? list->sizeHintForRow(0) : 20;
    const int frame = 2 * list->frameWidth();
    list->setFixedHeight(std::min(rows, 16) * row + frame + 2);
    list->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
}

} // namespace

PlotControls::PlotControls(QWidget *parent)
    : QWidget(parent), m_drones(new QListWidget(this)), m_series(new QListWidget(this)), m_window(new QSpinBox(this)),
      m_pause(new QPushButton(tr("Pause"), this)), m_export(new QPushButton(tr("Export…"), this))
{
    m_drones->setObjectName(QStringLiteral("droneList"));
    m_series->setObjectName(QStringLiteral("seriesList"));
    m_window->setObjectName(QStringLiteral("windowSeconds"));
    m_pause->setObjectName(QStringLiteral("pauseButton"));
    m_export->setObjectName(QStringLiteral("exportButton"));

    m_window->setRange(5, 600);
    m_window->setValue(30);
    m_window->setSuffix(tr(" s"));
    m_window->setToolTip(tr("Sliding window: the plots keep and show this many seconds"));
    m_pause->setCheckable(true);
    m_pause->setToolTip(tr("Freeze the plots to zoom (wheel) and pan (drag); data keeps arriving and shows on resume"));
    m_export->setToolTip(tr("Save the plots as shown, as PNG or PDF"));

    for (PlotSeries s : kAllPlotSeries) {
        auto *item = new QListWidgetItem(seriesInfo(s).name, m_series);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        item->setCheckState(seriesInfo(s).shownByDefault ? Qt::Checked : Qt::Unchecked);
        item->setData(Qt::UserRole, static_cast<int>(s));
    }
    fitList(m_series);
    fitList(m_drones);

    auto *form = new QFormLayout;
    form->setContentsMargins(0, 0, 0, 0);
    form->addRow(tr("Window"), m_window);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_pause);
    buttons->addWidget(m_export);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(new QLabel(tr("Drones"), this));
    layout->addWidget(m_drones);
    layout->addWidget(new QLabel(tr("Series"), this));
    layout->addWidget(m_series);
    layout->addStretch(1);
    setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);

    connect(m_drones, &QListWidget::itemChanged, this, [this](QListWidgetItem *item) { itemChanged(m_drones, item); });
    connect(m_series, &QListWidget::itemChanged, this, [this](QListWidgetItem *item) { itemChanged(m_series, item); });
    connect(m_window, &QSpinBox::valueChanged, this, &PlotControls::windowChanged);
    connect(m_pause, &QPushButton::toggled, this, [this](bool paused) {
        m_pause->setText(paused ? tr("Resume") : tr("Pause"));
        emit pauseToggled(paused);
    });
    connect(m_export, &QPushButton::clicked, this, &PlotControls::exportRequested);
}

void PlotControls::setDrones(const QStringList &names)
{
    const QSignalBlocker block(m_drones);
    for (qsizetype i = 0; i < names.size(); ++i) {
        const int row = static_cast<int>(i);
        QListWidgetItem *item = m_drones->item(row);
        if (!item) {
            item = new QListWidgetItem(m_drones);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
            item->setCheckState(Qt::Checked);
            item->setIcon(swatch(droneColor(row)));
        }
        item->setText(names[i]);
    }
    while (m_drones->count() > names.size())
        delete m_drones->takeItem(m_drones->count() - 1);
    fitList(m_drones);
}

void PlotControls::setDroneChecked(int drone, bool checked)
{
    if (QListWidgetItem *item = m_drones->item(drone))
        item->setCheckState(checked ? Qt::Checked : Qt::Unchecked); // emits droneToggled
}

void PlotControls::setSeriesChecked(PlotSeries series, bool checked)
{
    if (QListWidgetItem *item = m_series->item(static_cast<int>(series)))
        item->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
}

void PlotControls::setWindowSeconds(int seconds) { m_window->setValue(seconds); }

void PlotControls::setPaused(bool paused) { m_pause->setChecked(paused); }

void PlotControls::itemChanged(QListWidget *list, QListWidgetItem *item)
{
    const bool checked = item->checkState() == Qt::Checked;
    if (list == m_drones)
        emit droneToggled(m_drones->row(item), checked);
    else
        emit seriesToggled(static_cast<PlotSeries>(item->data(Qt::UserRole).toInt()), checked);
}

} // namespace swarm::ui
