#pragma once

#include <span>

class QTableView;

namespace swarm::ui {

/// Which columns of a table may give way when it is narrower than its contents.
struct ColumnFitRules
{
    int stretch = -1;               ///< takes what is left over
    std::span<const int> optional;  ///< hidden first, the last one first (shown elsewhere)
    std::span<const int> elastic;   ///< then narrowed, their text elided (cells carry a tooltip)
    int elasticMinimum = 60;        ///< px an elastic column keeps
};

/// Sizes the columns of `table` to its viewport so that no horizontal scroll bar is needed: each
/// column gets the width of its contents and header; a surplus goes to the stretch column; a
/// shortfall hides optional columns, then narrows the elastic ones, then all in proportion
/// (QTableView elides their text, Qt::ElideRight by default). Call it after the rows change and
/// when the view resizes.
void fitColumns(QTableView &table, const ColumnFitRules &rules);

} // namespace swarm::ui
