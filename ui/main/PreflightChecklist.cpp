#include "main/PreflightChecklist.h"

#include "main/FlightStateStyle.h"

#include <QAction>
#include <QBrush>
#include <QHeaderView>
#include <QLabel>
#include <QToolButton>
#include <QTreeWidget>
#include <QResizeEvent>
#include <QStyledItemDelegate>
#include <QVBoxLayout>

#include <algorithm>

namespace swarm::ui {

namespace {

using engine::FlightState;

// One row of the tree as text: kind ("drone" or "line"), check, result, detail, colour ("pass",
// "fail", "warn" or ""). Kept as strings so a change is one comparison.
QStringList droneRow(const QString &name, const QString &verdict, const QString &detail, const QString &colour)
{
    return {QStringLiteral("drone"), name, verdict, detail, colour};
}

QStringList lineRow(const QString &check, bool passed, const QString &detail)
{
    return {QStringLiteral("line"), check, passed ? QStringLiteral("pass") : QStringLiteral("FAIL"), detail,
            passed ? QStringLiteral("pass") : QStringLiteral("fail")};
}

bool supervisorBlocks(const radio::SupervisorInfo &s)
{
    using radio::SupervisorSummary;
    const SupervisorSummary summary = s.summary();
    return summary == SupervisorSummary::Locked || summary == SupervisorSummary::Crashed || summary == SupervisorSummary::Tumbled;
}

QString whyNoChecklist(FlightState state)
{
    switch (state) {
    case FlightState::Idle: return QStringLiteral("not connected: Connect");
    case FlightState::Connecting: return QStringLiteral("connecting");
    case FlightState::Emergency: return QStringLiteral("stopped: Restart it if locked, then Connect");
    case FlightState::Crashed: return QStringLiteral("crashed: Restart it, then Connect");
    case FlightState::Lost: return QStringLiteral("lost: land or stop it");
    default: return QStringLiteral("in the air: no checklist while it flies");
    }
}

/// Rows as tall as their wrapped "Measured, limit" text at the column's width now: QTreeView
/// sizes a row from its delegate's hint, which by itself does not know the column's width.
class WrappedDetailDelegate : public QStyledItemDelegate
{
public:
    explicit WrappedDetailDelegate(QTreeWidget *tree) : QStyledItemDelegate(tree), m_tree(tree) {}

    QSize sizeHint(const QStyleOptionViewItem &option, const QModelIndex &index) const override
    {
        QSize hint = QStyledItemDelegate::sizeHint(option, index);
        if (index.column() != PreflightChecklist::Detail)
            return hint;
        const int width = m_tree->header()->sectionSize(PreflightChecklist::Detail) - 2 * kTextMargin;
        if (width <= 0)
            return hint;
        const QRect text = option.fontMetrics.boundingRect(QRect(0, 0, width, 10000), Qt::TextWordWrap, index.data().toString());
        hint.setHeight(std::max(hint.height(), text.height() + 2));
        return hint;
    }

private:
    /// px the style keeps free on either side of an item's text (QCommonStyle's focus frame margin + 1).
    static constexpr int kTextMargin = 4;
    QTreeWidget *m_tree;
};

} // namespace

PreflightChecklist::PreflightChecklist(QAction *authorise, QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("preflightChecklist"));
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName(QStringLiteral("preflightTree"));
    m_tree->setColumnCount(3);
    m_tree->setHeaderLabels({QStringLiteral("Drone / check"), QStringLiteral("Result"), QStringLiteral("Measured, limit")});
    m_tree->header()->setSectionResizeMode(Check, QHeaderView::ResizeToContents);
    m_tree->header()->setSectionResizeMode(Result, QHeaderView::ResizeToContents);
    m_tree->header()->setStretchLastSection(true);
    // A measured value and its limit wrap onto a second line rather than end in "...": the rows
    // take their height from the column's width, so they are laid out again when it changes.
    m_tree->setWordWrap(true);
    m_tree->setTextElideMode(Qt::ElideNone);
    m_tree->setItemDelegate(new WrappedDetailDelegate(m_tree));
    connect(m_tree->header(), &QHeaderView::sectionResized, m_tree, [this] { m_tree->doItemsLayout(); });
    m_tree->setRootIsDecorated(true);
    m_tree->setSelectionMode(QAbstractItemView::NoSelection);

    auto *button = new QToolButton(this);
    button->setObjectName(QStringLiteral("authoriseButton"));
    button->setDefaultAction(authorise);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    button->setMinimumHeight(28);
    auto *hint = new QLabel(QStringLiteral("Authorise clears the drones whose every line is green; Take off then lifts "
                                           "them. A red drone stays on the ground."), this);
    hint->setWordWrap(true);
    hint->setStyleSheet(QStringLiteral("color: #5f6368;"));

    m_sortie = new QLabel(this);
    m_sortie->setObjectName(QStringLiteral("sortieSummary"));
    m_sortie->setWordWrap(true);
    m_sortie->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_sortie->hide();

    // The tree, and beside or under it the button, the hint and the sortie's summary: beside it
    // when the dock is wide and low (under the workspace on a 1280 x 800 screen), so the tree keeps
    // the height for its lines.
    auto *side = new QWidget(this);
    auto *sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(0, 0, 0, 0);
    sideLayout->addWidget(button);
    sideLayout->addWidget(hint);
    sideLayout->addWidget(m_sortie);
    sideLayout->addStretch(1);
    m_side = side;
    m_layout = new QBoxLayout(QBoxLayout::TopToBottom, this);
    m_layout->setContentsMargins(4, 4, 4, 4);
    m_layout->addWidget(m_tree, 1);
    m_layout->addWidget(side);
}

void PreflightChecklist::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    const bool wide = width() > 3 * height();
    m_layout->setDirection(wide ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
    // Beside the tree the column is as wide as the button's text wants, and a bit more for the hint.
    m_side->setFixedWidth(wide ? std::max(240, m_side->minimumSizeHint().width()) : QWIDGETSIZE_MAX);
    if (!wide)
        m_side->setMinimumWidth(0);
}

void PreflightChecklist::setSortieSummary(const QString &text)
{
    m_sortie->setText(text);
    m_sortie->setVisible(!text.isEmpty());
}

void PreflightChecklist::setDrones(const QStringList &names)
{
    m_names = names;
    m_shown.clear();
    m_items.clear();
    m_tree->clear();
}

void PreflightChecklist::setSnapshot(const engine::EngineSnapshot &snapshot)
{
    std::vector<QStringList> rows;
    const std::size_t n = std::min(snapshot.drones.size(), snapshot.readiness.size());
    for (std::size_t i = 0; i < n; ++i) {
        const QString name = m_names.value(static_cast<qsizetype>(i), QStringLiteral("drone %1").arg(i));
        const engine::DroneReadiness &r = snapshot.readiness[i];
        const FlightState state = snapshot.drones[i].state;
        const std::vector<engine::PreflightItem> &items = r.preflight.items;
        if (items.empty()) {
            rows.push_back(droneRow(name, stateCellText(state), whyNoChecklist(state), QString()));
            // The supervisor still speaks for a drone without a checklist: after an emergency stop
            // it says the drone must be restarted.
            rows.push_back(lineRow(QStringLiteral("supervisor"), !supervisorBlocks(r.supervisor), r.supervisor.summaryText()));
            continue;
        }
        const bool passed = r.preflight.passed();
        int failed = 0;
        for (const engine::PreflightItem &item : items)
            failed += item.passed ? 0 : 1;
        const QString verdict = r.authorised ? QStringLiteral("AUTHORISED")
            : passed                         ? QStringLiteral("passed")
                                             : QStringLiteral("FAILED");
        const QString detail = r.authorised ? QStringLiteral("takes off with the next Take off")
            : passed                        ? QStringLiteral("every check passed: Authorise")
                                            : QStringLiteral("%1 of %2 checks failed: stays on the ground").arg(failed).arg(items.size());
        rows.push_back(droneRow(name, verdict, detail, passed ? QStringLiteral("pass") : QStringLiteral("fail")));
        for (const engine::PreflightItem &item : items)
            rows.push_back(lineRow(item.check, item.passed, item.detail));
    }
    show(rows);
}

void PreflightChecklist::show(const std::vector<QStringList> &rows)
{
    if (rows == m_shown)
        return;
    const auto kinds = [](const std::vector<QStringList> &list) {
        QStringList k;
        for (const QStringList &row : list)
            k << row[0];
        return k;
    };
    if (kinds(rows) != kinds(m_shown)) {
        // Another shape (a drone connected, landed or took off): new items, expanded.
        m_tree->clear();
        m_items.clear();
        QTreeWidgetItem *drone = nullptr;
        QFont bold = m_tree->font();
        bold.setBold(true);
        for (const QStringList &row : rows) {
            const bool isDrone = row[0] == QLatin1String("drone");
            auto *item = isDrone || !drone ? new QTreeWidgetItem(m_tree) : new QTreeWidgetItem(drone);
            if (isDrone) {
                item->setFont(Check, bold);
                item->setFont(Result, bold);
                drone = item;
            }
            m_items.push_back(item);
        }
        m_tree->expandAll();
    }
    // The same shape: only texts and colours change, the operator's collapsed rows stay so.
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const QStringList &row = rows[i];
        QTreeWidgetItem *item = m_items[i];
        item->setText(Check, row[1]);
        item->setText(Result, row[2]);
        item->setText(Detail, row[3]);
        item->setToolTip(Detail, row[3]);
        const QColor colour = row[4] == QLatin1String("pass") ? passedColour()
            : row[4] == QLatin1String("fail")                 ? failedColour()
                                                              : QColor();
        for (int c = Check; c <= Detail; ++c) {
            item->setBackground(c, colour.isValid() ? QBrush(colour) : QBrush());
            item->setForeground(c, colour.isValid() ? QBrush(Qt::black) : QBrush()); // readable in a dark theme too
        }
    }
    m_shown = rows;
}

} // namespace swarm::ui
