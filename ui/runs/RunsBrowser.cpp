#include "runs/RunsBrowser.h"

#include "log/RunCsvExporter.h"
#include "log/RunDeleter.h"
#include "report/Report.h"
#include "report/StudyReport.h"
#include "runs/ColumnFit.h"
#include "runs/RunMetricsSummary.h"
#include "runs/RunsColumn.h"
#include "runs/RunsLogging.h"
#include "session/RunStoreLocation.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QTableView>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <functional>

namespace swarm::ui {

namespace {

constexpr int kRunIdRole = Qt::UserRole + 1;
constexpr int kSortRole = Qt::UserRole + 2;
// The metric columns repeat what the metrics pane beside the table shows for the selected runs:
// a narrow table hides them (the last first) before it elides the mission and start time.
constexpr std::array<int, 4> kMetricColumns{RunsColumn::Drones, RunsColumn::TimeToFormation, RunsColumn::MeanDeviation,
                                            RunsColumn::MinDistance};
constexpr std::array<int, 2> kElidedColumns{RunsColumn::Mission, RunsColumn::Started};

QStandardItem *cell(const QString &text, const QVariant &sortValue)
{
    auto *item = new QStandardItem(text);
    item->setEditable(false);
    item->setData(sortValue, kSortRole);
    item->setToolTip(text); // the whole text where a narrow column elides it
    return item;
}

QStandardItem *numberCell(std::optional<double> value, int decimals, double scale = 1.0)
{
    const std::optional<double> shown = value ? std::optional<double>(*value * scale) : std::nullopt;
    auto *item = cell(runtext::number(shown, decimals), shown ? QVariant(*shown) : QVariant(-1.0));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

/// Sets the cursor to "busy" for the lifetime of the object (report rendering takes seconds).
class BusyCursor
{
public:
    BusyCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
    ~BusyCursor() { QApplication::restoreOverrideCursor(); }
    BusyCursor(const BusyCursor &) = delete;
    BusyCursor &operator=(const BusyCursor &) = delete;
};

} // namespace

RunsBrowser::RunsBrowser(QWidget *parent) : QWidget(parent)
{
    m_chooseExportDirectory = [this] {
        return QFileDialog::getExistingDirectory(this, tr("Export the run as CSV into…"));
    };

    m_status = new QLabel(tr("No run store open."));
    m_status->setObjectName(QStringLiteral("storeStatus"));
    m_status->setWordWrap(true);

    m_model = new QStandardItemModel(0, RunsColumn::kRunColumns, this);
    setColumns();
    m_sorted = new QSortFilterProxyModel(this);
    m_sorted->setSourceModel(m_model);
    m_sorted->setSortRole(kSortRole);

    m_table = new QTableView;
    m_table->setObjectName(QStringLiteral("runsTable"));
    m_table->setModel(m_sorted);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(RunsColumn::RunId, Qt::DescendingOrder); // newest first
    m_table->verticalHeader()->hide();
    m_table->setAlternatingRowColors(true);
    m_table->horizontalHeader()->setStretchLastSection(false);
    // One line per run: narrow columns elide (the tooltip is whole), headers too.
    m_table->setWordWrap(false);
    m_table->horizontalHeader()->setTextElideMode(Qt::ElideRight);
    // Headers of selected columns turn bold by default, wider than the width they were fitted
    // and elided for: clipped on both sides instead of elided.
    m_table->horizontalHeader()->setHighlightSections(false);
    m_table->horizontalHeader()->setMinimumSectionSize(24);
    m_table->viewport()->installEventFilter(this); // fitRunColumns on every resize
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, &RunsBrowser::updateSelection);
    connect(m_table, &QTableView::doubleClicked, this, &RunsBrowser::onReport);

    m_compare = new QTableWidget;
    m_compare->setObjectName(QStringLiteral("compareTable"));
    m_compare->setToolTip(tr("The metrics of the selected runs (Ctrl+click, Shift+click to compare several side by "
                             "side). With several formation episodes the worst one is shown; the best value of a row "
                             "is bold."));
    m_compare->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_compare->setSelectionMode(QAbstractItemView::NoSelection);
    m_compare->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_compare->verticalHeader()->setDefaultSectionSize(m_compare->fontMetrics().height() + 4);
    m_compare->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // fitComparison makes it tall enough
    m_compare->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);

    // Beside the runs table, as wide as its columns (fitComparison): a layout, not a splitter,
    // so the table always gives way to it.
    auto *split = new QHBoxLayout;
    split->addWidget(m_table, 1);
    split->addWidget(m_compare, 0, Qt::AlignTop);
    m_reportLine = new ReportLine;

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);
    layout->addWidget(buildButtons());
    layout->addWidget(m_status);
    layout->addWidget(m_reportLine);
    layout->addLayout(split, 1);

    m_computeTimer = new QTimer(this);
    m_computeTimer->setSingleShot(true);
    m_computeTimer->setInterval(0); // one run per event-loop turn: the window stays responsive
    connect(m_computeTimer, &QTimer::timeout, this, &RunsBrowser::computeNext);
    m_clock = new QTimer(this);
    m_clock->setInterval(1000);
    connect(m_clock, &QTimer::timeout, this, &RunsBrowser::showLiveDurations);
    updateSelection();
}

void RunsBrowser::setColumns()
{
    m_model->setColumnCount(m_study != 0 ? RunsColumn::Count : RunsColumn::kRunColumns);
    const QStringList headers{tr("Run"),        tr("Started (UTC)"),  tr("Mission"),
                              tr("Status"),     tr("Duration [s]"),   tr("Drones"),
                              tr("T_f [s]"),    tr("Mean dev. [cm]"), tr("Min distance [m]"),
                              tr("Controller"), tr("Seed"),           tr("Faults")};
    const QStringList tips{tr("Run id in the store"),
                           tr("Wall-clock start, UTC"),
                           tr("Mission name"),
                           tr("running, finished or aborted"),
                           tr("Time of the last sample (docs/metrics.md)"),
                           tr("Drones of the run"),
                           tr("Time to formation of the worst formation episode: every drone within 5 cm; – if never"),
                           tr("Mean deviation from the slot over the 10 s after T_f, worst episode"),
                           tr("Closest approach of two airborne drones"),
                           tr("The controller of the study's cell"),
                           tr("The seed of the study's cell"),
                           tr("Whether the cell flew with the study's faults")};
    for (int c = 0; c < m_model->columnCount(); ++c) {
        m_model->setHeaderData(c, Qt::Horizontal, headers[c], Qt::DisplayRole);
        m_model->setHeaderData(c, Qt::Horizontal, tips[c], Qt::ToolTipRole);
    }
}

void RunsBrowser::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    fitComparison();
}

bool RunsBrowser::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_table->viewport() && event->type() == QEvent::Resize)
        fitRunColumns();
    return QWidget::eventFilter(watched, event);
}

void RunsBrowser::fitRunColumns()
{
    ColumnFitRules rules;
    rules.stretch = RunsColumn::Mission;
    rules.optional = kMetricColumns;
    rules.elastic = kElidedColumns;
    rules.elasticMinimum = m_table->fontMetrics().horizontalAdvance(QStringLiteral("Mission…")) + 12;
    fitColumns(*m_table, rules);
}

void RunsBrowser::fitComparison()
{
    const QHeaderView *rows = m_compare->verticalHeader();
    const int frame = 2 * m_compare->frameWidth();
    m_compare->setFixedHeight(m_compare->horizontalHeader()->sizeHint().height() + rows->length() + frame);
    // As wide as its columns, at most half the browser: many compared runs scroll sideways
    // inside the pane, not the tab.
    const int contents = rows->width() + m_compare->horizontalHeader()->length() + frame;
    m_compare->setFixedWidth(std::min(contents, std::max(width() / 2, 200)));
}

QString RunsBrowser::reportDirectory() const { return session::reportDirectoryFor(m_path); }

void RunsBrowser::showLiveDurations()
{
    const QDateTime now = QDateTime::currentDateTimeUtc();
    bool anyRunning = false;
    for (const log::RunSummary &run : m_runs) {
        const int row = rowOf(run.id);
        if (run.status != log::RunStatus::Running || row < 0 || !run.info.startedAt.isValid())
            continue;
        anyRunning = true;
        const double elapsed = static_cast<double>(run.info.startedAt.msecsTo(now)) / 1000.0;
        auto *duration = numberCell(elapsed, 0);
        duration->setToolTip(tr("Being recorded: %1 since it started (wall clock); the last sample's time once it "
                                "ends").arg(runtext::duration(elapsed)));
        m_model->setItem(row, RunsColumn::Duration, duration);
    }
    if (anyRunning && !m_clock->isActive())
        m_clock->start();
    else if (!anyRunning)
        m_clock->stop();
}

QWidget *RunsBrowser::buildButtons()
{
    auto *row = new QWidget;
    auto *layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *refreshButton = new QPushButton(tr("Refresh"));
    refreshButton->setObjectName(QStringLiteral("refreshButton"));
    connect(refreshButton, &QPushButton::clicked, this, &RunsBrowser::refresh);
    m_studySelector = new QComboBox;
    m_studySelector->setObjectName(QStringLiteral("studySelector"));
    m_studySelector->setToolTip(tr("Every run, or only the runs of one comparison study with their cells"));
    m_studySelector->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    connect(m_studySelector, &QComboBox::activated, this,
            [this](int index) { showStudy(m_studySelector->itemData(index).toLongLong()); });
    m_studyReport = new QPushButton(tr("Study report"));
    m_studyReport->setObjectName(QStringLiteral("studyReportButton"));
    connect(m_studyReport, &QPushButton::clicked, this, &RunsBrowser::onStudyReport);
    m_report = new QPushButton(tr("Open report"));
    m_report->setObjectName(QStringLiteral("reportButton"));
    connect(m_report, &QPushButton::clicked, this, &RunsBrowser::onReport);
    m_compareReport = new QPushButton(tr("Comparison report"));
    m_compareReport->setObjectName(QStringLiteral("compareReportButton"));
    connect(m_compareReport, &QPushButton::clicked, this, &RunsBrowser::onCompareReport);
    m_export = new QPushButton(tr("Export CSV…"));
    m_export->setObjectName(QStringLiteral("exportButton"));
    connect(m_export, &QPushButton::clicked, this, &RunsBrowser::onExport);
    m_delete = new QPushButton(tr("Delete…"));
    m_delete->setObjectName(QStringLiteral("deleteButton"));
    connect(m_delete, &QPushButton::clicked, this, &RunsBrowser::onDelete);
    layout->addWidget(refreshButton);
    layout->addWidget(m_studySelector);
    layout->addWidget(m_studyReport);
    layout->addSpacing(12);
    layout->addWidget(m_report);
    layout->addWidget(m_compareReport);
    layout->addWidget(m_export);
    layout->addStretch(1);
    layout->addWidget(m_delete); // apart from the others: it cannot be undone
    return row;
}

void RunsBrowser::setDatabase(const QString &path)
{
    m_path = path;
    m_reader.reset();
    m_cache.clear();
    m_study = 0;
    refresh();
}

void RunsBrowser::showStudy(qint64 studyId)
{
    if (studyId == m_study)
        return;
    m_study = studyId;
    refresh();
}

void RunsBrowser::readStudies()
{
    m_studies.clear();
    m_cells.clear();
    if (!m_path.isEmpty() && QFileInfo::exists(m_path)) {
        // Its own read-only connection: a store older than schema 5 has no studies and says so.
        auto store = log::StudyStore::openReadOnly(m_path);
        auto studies = store ? store.value().studies() : Result<std::vector<log::StudyInfo>>(store.error());
        if (studies)
            m_studies = std::move(studies).value();
        else
            qCWarning(lcRuns) << studies.error().toString();
        const bool known = std::any_of(m_studies.begin(), m_studies.end(),
                                       [this](const log::StudyInfo &s) { return s.id == m_study; });
        if (!known)
            m_study = 0;
        if (m_study != 0) {
            if (auto runs = store.value().runs(m_study); runs) {
                for (const log::StudyRun &run : runs.value())
                    m_cells.emplace(run.runId, run.cell);
            } else {
                qCWarning(lcRuns) << runs.error().toString();
            }
        }
    } else {
        m_study = 0;
    }
    const QSignalBlocker quiet(m_studySelector);
    m_studySelector->clear();
    m_studySelector->addItem(tr("All runs"), qint64{0});
    for (const log::StudyInfo &study : m_studies) {
        m_studySelector->addItem(
            tr("Study %1: %2 (%3 runs, %4)").arg(study.id).arg(study.name).arg(study.runCount).arg(study.status),
            study.id);
        if (study.id == m_study)
            m_studySelector->setCurrentIndex(m_studySelector->count() - 1);
    }
    m_studySelector->setEnabled(!m_studies.empty());
    m_studyReport->setEnabled(m_study != 0);
    m_studyReport->setToolTip(m_study != 0 ? tr("Write the study's report (HTML: a table per mission, the compute "
                                                "scaling, deviations and distances) and open it")
                                           : tr("Choose a study first"));
    setColumns();
}

void RunsBrowser::refresh()
{
    const std::vector<qint64> selected = selectedRuns();
    m_model->removeRows(0, m_model->rowCount());
    m_runs.clear();
    m_pending.clear();
    readStudies();
    if (m_path.isEmpty()) {
        m_status->setText(tr("No run store open."));
        updateSelection();
        return;
    }
    if (!m_reader) {
        if (!QFileInfo::exists(m_path)) {
            m_status->setText(tr("%1: no run store yet; flights are recorded here.").arg(m_path));
            updateSelection();
            return;
        }
        Result<log::RunReader> opened = log::RunReader::open(m_path);
        if (!opened) {
            m_status->setText(opened.error().toString());
            qCWarning(lcRuns) << opened.error().toString();
            updateSelection();
            return;
        }
        m_reader.emplace(std::move(opened).value());
    }
    Result<std::vector<log::RunSummary>> runs = m_reader->listRuns();
    if (!runs) {
        m_status->setText(runs.error().toString());
        qCWarning(lcRuns) << runs.error().toString();
        updateSelection();
        return;
    }
    m_runs = std::move(runs).value();
    if (m_study != 0)
        std::erase_if(m_runs, [this](const log::RunSummary &run) { return !m_cells.contains(run.id); });

    // A run being recorded changes: never serve its metrics from the cache. Deleted runs go.
    std::erase_if(m_cache, [this](const auto &entry) {
        const log::RunSummary *run = summary(entry.first);
        return !run || run->status == log::RunStatus::Running;
    });
    m_table->setSortingEnabled(false); // rows keep their index while they are filled
    for (const log::RunSummary &run : m_runs) {
        const int row = m_model->rowCount();
        m_model->insertRow(row);
        fillRow(row, run);
        if (m_cache.contains(run.id))
            showMetrics(run.id);
        else
            m_pending.push_back(run.id);
    }
    // Newest first, as the table lists them: the run just flown gets its metrics at the first
    // event-loop turn, not after every older run of the store.
    std::sort(m_pending.begin(), m_pending.end(), std::greater<>());
    m_table->setSortingEnabled(true);
    showLiveDurations();
    const QString store = QDir::toNativeSeparators(m_path);
    if (m_study != 0)
        m_status->setText(tr("%1 runs of study %2 in %3").arg(m_runs.size()).arg(m_study).arg(store));
    else
        m_status->setText((m_runs.size() == 1 ? tr("1 run in %1") : tr("%1 runs in %2").arg(m_runs.size())).arg(store));
    selectRuns(selected);
    updateSelection();
    fitRunColumns();
    if (!m_pending.empty())
        m_computeTimer->start();
}

void RunsBrowser::fillRow(int row, const log::RunSummary &run)
{
    auto *id = cell(QString::number(run.id), run.id);
    id->setData(run.id, kRunIdRole);
    id->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_model->setItem(row, RunsColumn::RunId, id);
    const QDateTime started = run.info.startedAt.toUTC();
    m_model->setItem(row, RunsColumn::Started, cell(started.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")), started));
    m_model->setItem(row, RunsColumn::Mission, cell(run.info.missionName, run.info.missionName));
    auto *status = cell(QString::fromLatin1(log::runStatusName(run.status)), static_cast<int>(run.status));
    if (run.status == log::RunStatus::Running) {
        status->setForeground(QColor(43, 108, 176));
        status->setToolTip(tr("Being recorded: the session goes on after a landing. Its metrics are those at the "
                              "end of the last sortie; the run finishes when the simulation stops or restarts."));
    }
    else if (run.status == log::RunStatus::Aborted)
        status->setForeground(QColor(192, 86, 33));
    m_model->setItem(row, RunsColumn::Status, status);
    if (const auto found = m_cells.find(run.id); m_study != 0 && found != m_cells.end()) {
        const log::StudyCell &c = found->second;
        m_model->setItem(row, RunsColumn::Controller, cell(c.controller, c.controller));
        auto *seed = cell(QString::number(c.seed), QVariant::fromValue<qulonglong>(c.seed));
        seed->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_model->setItem(row, RunsColumn::Seed, seed);
        m_model->setItem(row, RunsColumn::Faults, cell(c.faults ? tr("with") : tr("without"), c.faults));
    }
    for (int c = RunsColumn::Duration; c < RunsColumn::kRunColumns; ++c) {
        auto *pending = cell(QStringLiteral("…"), -1.0);
        pending->setToolTip(tr("Computing the metrics…"));
        m_model->setItem(row, c, pending);
    }
}

int RunsBrowser::rowOf(qint64 runId) const
{
    for (int row = 0; row < m_model->rowCount(); ++row) {
        if (m_model->item(row, RunsColumn::RunId)->data(kRunIdRole).toLongLong() == runId)
            return row;
    }
    return -1;
}

void RunsBrowser::showMetrics(qint64 runId)
{
    const int row = rowOf(runId);
    const auto found = m_cache.find(runId);
    if (row < 0 || found == m_cache.end())
        return;
    const CachedMetrics &cached = found->second;
    const log::RunSummary *run = summary(runId);
    const bool running = run && run->status == log::RunStatus::Running; // its duration ticks instead
    if (!cached.metrics) {
        for (int c = running ? RunsColumn::Drones : RunsColumn::Duration; c < RunsColumn::kRunColumns; ++c) {
            auto *none = cell(QStringLiteral("–"), -1.0);
            none->setToolTip(cached.error);
            m_model->setItem(row, c, none);
        }
        return;
    }
    const log::RunMetrics &m = *cached.metrics;
    const RunMetricsSummary s = RunMetricsSummary::of(m);
    if (!running) {
        auto *duration = numberCell(m.duration, 1);
        duration->setToolTip(runtext::duration(m.duration));
        m_model->setItem(row, RunsColumn::Duration, duration);
    }
    m_model->setItem(row, RunsColumn::Drones, numberCell(static_cast<double>(m.droneCount), 0));
    auto *tf = numberCell(s.timeToFormation, 2);
    if (s.episodes == 0)
        tf->setToolTip(tr("No formation episode in this run"));
    else if (s.neverFormed)
        tf->setToolTip(tr("An episode never had every drone within %1 cm").arg(m.settings.formationThreshold * 100.0));
    else
        tf->setToolTip(s.episodes == 1 ? tr("1 formation episode") : tr("%1 formation episodes").arg(s.episodes));
    m_model->setItem(row, RunsColumn::TimeToFormation, tf);
    m_model->setItem(row, RunsColumn::MeanDeviation, numberCell(s.meanDeviation, 2, 100.0));
    auto *closest = numberCell(s.minDistance, 3);
    if (m.minInterDroneDistance)
        closest->setToolTip(tr("Drones %1 and %2 at t = %3 s").arg(m.closestPairA).arg(m.closestPairB).arg(m.closestPairTime, 0, 'f', 2));
    m_model->setItem(row, RunsColumn::MinDistance, closest);
}

void RunsBrowser::computeNext()
{
    while (!m_pending.empty()) {
        const qint64 runId = m_pending.front();
        m_pending.erase(m_pending.begin());
        if (m_cache.contains(runId) || !m_reader)
            continue;
        Result<log::RunMetrics> computed = log::computeRunMetrics(*m_reader, runId);
        CachedMetrics entry;
        if (computed)
            entry.metrics = std::move(computed).value();
        else
            entry.error = computed.error().toString();
        m_cache[runId] = std::move(entry);
        showMetrics(runId);
        const std::vector<qint64> selected = selectedRuns();
        if (std::find(selected.begin(), selected.end(), runId) != selected.end())
            updateSelection();
        emit metricsComputed(runId);
        break;
    }
    if (!m_pending.empty())
        m_computeTimer->start();
}

bool RunsBrowser::metricsPending() const { return !m_pending.empty(); }

std::optional<log::RunMetrics> RunsBrowser::metrics(qint64 runId) const
{
    const auto found = m_cache.find(runId);
    return found == m_cache.end() ? std::nullopt : found->second.metrics;
}

const log::RunSummary *RunsBrowser::summary(qint64 runId) const
{
    const auto found = std::find_if(m_runs.begin(), m_runs.end(), [runId](const log::RunSummary &r) { return r.id == runId; });
    return found == m_runs.end() ? nullptr : &*found;
}

std::vector<qint64> RunsBrowser::selectedRuns() const
{
    std::vector<qint64> ids;
    for (const QModelIndex &index : m_table->selectionModel()->selectedRows(RunsColumn::RunId))
        ids.push_back(m_sorted->data(index, kRunIdRole).toLongLong());
    std::sort(ids.begin(), ids.end());
    return ids;
}

void RunsBrowser::selectRuns(const std::vector<qint64> &runIds)
{
    QItemSelection selection;
    for (const qint64 id : runIds) {
        const int row = rowOf(id);
        if (row < 0)
            continue;
        const QModelIndex index = m_sorted->mapFromSource(m_model->index(row, RunsColumn::RunId));
        selection.select(index, index);
    }
    m_table->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void RunsBrowser::updateSelection()
{
    const std::vector<qint64> ids = selectedRuns();
    std::vector<ComparedRun> compared;
    for (const qint64 id : ids) {
        const log::RunSummary *run = summary(id);
        if (!run)
            continue;
        ComparedRun c{*run, std::nullopt, QString()};
        if (const auto found = m_cache.find(id); found != m_cache.end()) {
            c.metrics = found->second.metrics;
            c.metricsError = found->second.metrics ? QString() : found->second.error;
        }
        compared.push_back(std::move(c));
    }
    showComparison(*m_compare, compared);
    fitComparison();

    const bool one = ids.size() == 1;
    m_report->setEnabled(one);
    m_report->setToolTip(one ? tr("Write the run's report (HTML) and open it") : tr("Select one run"));
    m_compareReport->setEnabled(ids.size() >= 2);
    m_compareReport->setToolTip(ids.size() >= 2 ? tr("One report comparing the selected runs") : tr("Select two or more runs"));
    m_export->setEnabled(one);
    m_export->setToolTip(one ? tr("One CSV file per table of the run, as swarmstation-cli export writes them")
                             : tr("Select one run"));
    const log::RunSummary *run = one ? summary(ids.front()) : nullptr;
    const bool running = run && run->status == log::RunStatus::Running;
    m_delete->setEnabled(one && !running);
    m_delete->setToolTip(running ? tr("Run %1 is still being recorded; it can be deleted once it has finished").arg(run->id)
                                 : (one ? tr("Delete the run and all its rows from the store (asks first)") : tr("Select one run")));
}

Result<QStringList> RunsBrowser::exportRun(qint64 runId, const QString &directory)
{
    auto exported = log::RunCsvExporter::exportRun(m_path, runId, directory);
    if (!exported)
        return exported.error();
    QStringList written;
    for (const log::ExportedFile &file : exported.value())
        written << QDir(directory).filePath(file.fileName);
    written << QDir(directory).filePath(log::RunCsvExporter::fileNames().constLast()); // README.txt
    m_status->setText(
        tr("Exported run %1 to %2 (%3 files)").arg(runId).arg(QDir::toNativeSeparators(directory)).arg(written.size()));
    qCInfo(lcRuns) << "exported run" << runId << "to" << directory;
    return written;
}

Result<QString> RunsBrowser::writeReport(qint64 runId, const std::vector<qint64> &compare)
{
    const QString directory = reportDirectory();
    if (!QDir().mkpath(directory))
        return makeError(directory, QStringLiteral("cannot create the report directory"));
    QString name = QStringLiteral("run-%1").arg(runId);
    if (!compare.empty()) {
        name = QStringLiteral("compare-%1").arg(runId);
        for (const qint64 other : compare)
            name += QStringLiteral("-%1").arg(other);
    }
    const BusyCursor busy;
    return report::writeReport(m_path, runId, compare, QDir(directory).filePath(name + QStringLiteral(".html")));
}

Result<QString> RunsBrowser::writeStudyReport(qint64 studyId)
{
    const QString directory = reportDirectory();
    if (!QDir().mkpath(directory))
        return makeError(directory, QStringLiteral("cannot create the report directory"));
    const BusyCursor busy;
    return report::writeStudyReport(m_path, studyId,
                                    QDir(directory).filePath(QStringLiteral("study-%1.html").arg(studyId)));
}

void RunsBrowser::onStudyReport()
{
    if (m_study != 0)
        openReport(writeStudyReport(m_study));
}

void RunsBrowser::openReport(const Result<QString> &written)
{
    if (!written) {
        qCWarning(lcRuns) << written.error().toString();
        QMessageBox::warning(this, tr("Report"), written.error().toString());
        return;
    }
    m_reportLine->open(written.value());
}

void RunsBrowser::onReport()
{
    const std::vector<qint64> ids = selectedRuns();
    if (ids.size() == 1)
        openReport(writeReport(ids.front(), {}));
}

void RunsBrowser::onCompareReport()
{
    const std::vector<qint64> ids = selectedRuns();
    if (ids.size() >= 2)
        openReport(writeReport(ids.front(), std::vector<qint64>(ids.begin() + 1, ids.end())));
}

void RunsBrowser::onExport()
{
    const std::vector<qint64> ids = selectedRuns();
    if (ids.size() != 1)
        return;
    const QString chosen = m_chooseExportDirectory ? m_chooseExportDirectory() : QString();
    if (chosen.isEmpty())
        return;
    // A folder per run, so exporting several runs into one place keeps them apart.
    const QString directory = QDir(chosen).filePath(QStringLiteral("run-%1").arg(ids.front()));
    const QStringList names = log::RunCsvExporter::fileNames();
    const bool exists = std::any_of(names.begin(), names.end(),
                                    [&](const QString &n) { return QFileInfo::exists(QDir(directory).filePath(n)); });
    if (exists && QMessageBox::question(this, tr("Export CSV"), tr("%1 already holds an export. Replace its files?").arg(directory))
                      != QMessageBox::Yes)
        return;
    if (Result<QStringList> written = exportRun(ids.front(), directory); !written)
        QMessageBox::warning(this, tr("Export CSV"), written.error().toString());
}

void RunsBrowser::onDelete()
{
    const std::vector<qint64> ids = selectedRuns();
    const log::RunSummary *run = ids.size() == 1 ? summary(ids.front()) : nullptr;
    if (!run || run->status == log::RunStatus::Running)
        return; // the button says why
    const qint64 runId = run->id;
    QMessageBox box(QMessageBox::Warning, tr("Delete run %1").arg(runId),
                    tr("Delete run %1 (%2, started %3 UTC, %4) from %5?\n\nIts samples, timing, events, radio packets and "
                       "telemetry are removed. This cannot be undone.")
                        .arg(runId)
                        .arg(run->info.missionName, run->info.startedAt.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                             QString::fromLatin1(log::runStatusName(run->status)), QDir::toNativeSeparators(m_path)),
                    QMessageBox::NoButton, this);
    box.setObjectName(QStringLiteral("deleteConfirmation"));
    QPushButton *confirm = box.addButton(tr("Delete run %1").arg(runId), QMessageBox::DestructiveRole);
    confirm->setObjectName(QStringLiteral("confirmDeleteButton"));
    QPushButton *cancel = box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(cancel);
    box.exec();
    if (box.clickedButton() != confirm)
        return;

    m_reader.reset(); // reopened by refresh(); no statement of ours spans the delete
    Result<qint64> deleted = log::RunDeleter::deleteRun(m_path, runId);
    if (!deleted) {
        qCWarning(lcRuns) << deleted.error().toString();
        QMessageBox::warning(this, tr("Delete run %1").arg(runId), deleted.error().toString());
    } else {
        qCInfo(lcRuns) << "deleted run" << runId << "(" << deleted.value() << "rows)";
        m_cache.erase(runId);
        emit runDeleted(runId);
    }
    refresh();
    if (deleted)
        m_status->setText(tr("Deleted run %1 (%2 rows).").arg(runId).arg(deleted.value()) + QLatin1Char(' ') + m_status->text());
}

} // namespace swarm::ui
