#include "main/EventLogView.h"

#include "main/EventLogModel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

namespace swarm::ui {

/// Keeps the rows whose kind is in the chosen category and whose time, drone, kind or message
/// contains the filter text (case-insensitive), and the separators between runs, so a filtered
/// log still says which run each row is from.
class EventLogFilter : public QSortFilterProxyModel
{
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

    void setCategory(const QString &category)
    {
        m_category = category;
        invalidateFilter();
    }
    void setText(const QString &text)
    {
        m_text = text;
        invalidateFilter();
    }

protected:
    bool filterAcceptsRow(int row, const QModelIndex &parent) const override
    {
        const QAbstractItemModel *source = sourceModel();
        if (source->index(row, 0, parent).data(EventLogModel::kSeparatorRole).toBool())
            return true;
        if (!m_category.isEmpty()) {
            const QString kind = source->index(row, EventLogModel::Kind, parent).data(EventLogModel::kKindRole).toString();
            if (EventLogModel::category(kind) != m_category)
                return false;
        }
        if (m_text.isEmpty())
            return true;
        for (int column = 0; column < EventLogModel::ColumnCount; ++column) {
            if (source->index(row, column, parent).data().toString().contains(m_text, Qt::CaseInsensitive))
                return true;
        }
        return false;
    }

private:
    QString m_category, m_text;
};

EventLogView::EventLogView(EventLogModel &model, QWidget *parent)
    : QWidget(parent), m_model(model), m_filter(new EventLogFilter(this))
{
    setObjectName(QStringLiteral("eventLogView"));
    m_filter->setSourceModel(&m_model);

    m_text = new QLineEdit(this);
    m_text->setObjectName(QStringLiteral("eventFilterEdit"));
    m_text->setPlaceholderText(QStringLiteral("Filter events (drone, kind or text)"));
    m_text->setClearButtonEnabled(true);
    m_text->setToolTip(QStringLiteral("Shows the events containing this text. Space and Esc still stop the drones here."));
    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("eventKindCombo"));
    m_kind->addItem(QStringLiteral("All kinds"), QString());
    for (const QString &category : {QStringLiteral("state"), QStringLiteral("command"), QStringLiteral("safety"), QStringLiteral("mission")})
        m_kind->addItem(category, category);
    m_kind->setToolTip(QStringLiteral("Show one kind of event: state changes, operator commands, safety rules, mission phases."));

    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("eventTable"));
    m_table->setModel(m_filter);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setWordWrap(false);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setColumnWidth(EventLogModel::Time, 80);
    m_table->setColumnWidth(EventLogModel::Drone, 70);
    m_table->setColumnWidth(EventLogModel::Kind, 190);

    auto *filters = new QHBoxLayout;
    filters->addWidget(m_text, 1);
    filters->addWidget(m_kind);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(filters);
    layout->addWidget(m_table);

    connect(m_text, &QLineEdit::textChanged, this, [this](const QString &text) { m_filter->setText(text); });
    connect(m_kind, &QComboBox::currentIndexChanged, this, [this] { m_filter->setCategory(m_kind->currentData().toString()); });
    // Follow the newest events unless the operator scrolled up to read older ones.
    QScrollBar *bar = m_table->verticalScrollBar();
    connect(bar, &QScrollBar::valueChanged, this, [this, bar](int value) { m_following = value >= bar->maximum(); });
    connect(m_filter, &QAbstractItemModel::rowsInserted, this, [this] {
        if (m_following)
            m_table->scrollToBottom();
    });
}

int EventLogView::visibleRows() const
{
    return m_filter->rowCount();
}

} // namespace swarm::ui
