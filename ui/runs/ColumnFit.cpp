#include "runs/ColumnFit.h"

#include <QHeaderView>
#include <QScrollBar>
#include <QStyle>
#include <QTableView>

#include <algorithm>
#include <vector>

namespace swarm::ui {

void fitColumns(QTableView &table, const ColumnFitRules &rules)
{
    QHeaderView *header = table.horizontalHeader();
    const QAbstractItemView &view = table; // sizeHintForColumn is public here, protected in QTableView
    const int columns = header->count();
    std::vector<int> wanted(static_cast<std::size_t>(columns));
    for (int c = 0; c < columns; ++c) {
        header->setSectionHidden(c, false);
        wanted[static_cast<std::size_t>(c)] = std::max(header->sectionSizeHint(c), view.sizeHintForColumn(c));
    }
    // The viewport, less a vertical scroll bar that more rows would bring.
    int available = table.viewport()->width();
    if (!table.verticalScrollBar()->isVisible())
        available -= table.style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, &table);
    auto total = [&] {
        int sum = 0;
        for (int c = 0; c < columns; ++c)
            sum += header->isSectionHidden(c) ? 0 : wanted[static_cast<std::size_t>(c)];
        return sum;
    };

    for (auto it = rules.optional.rbegin(); it != rules.optional.rend() && total() > available; ++it)
        header->setSectionHidden(*it, true);
    int excess = total() - available;
    for (const int c : rules.elastic) {
        if (excess <= 0)
            break;
        int &width = wanted[static_cast<std::size_t>(c)];
        const int give = std::min(excess, std::max(width - rules.elasticMinimum, 0));
        width -= give;
        excess -= give;
    }
    if (excess < 0 && rules.stretch >= 0)
        wanted[static_cast<std::size_t>(rules.stretch)] -= excess;
    // Still too wide: every shown column gives way in proportion (its text elided, the
    // tooltip whole) rather than a scroll bar hiding columns.
    if (excess > 0) {
        const double keep = static_cast<double>(available) / static_cast<double>(total());
        for (int c = 0; c < columns; ++c)
            wanted[static_cast<std::size_t>(c)] = static_cast<int>(wanted[static_cast<std::size_t>(c)] * keep);
    }
    for (int c = 0; c < columns; ++c)
        header->resizeSection(c, wanted[static_cast<std::size_t>(c)]);
}

} // namespace swarm::ui
