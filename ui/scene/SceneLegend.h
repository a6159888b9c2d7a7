#pragma once

#include <QStringList>
#include <qcustomplot.h>

#include <vector>

namespace swarm::ui {

class SceneModel;

/// The scene's key: what each mark means, with one entry per flight state present (the marker
/// fill), so the legend stays short and always true. Entries stand on empty graphs in `host`,
/// which draw nothing themselves; they are rebuilt only when what they describe changes, never
/// per frame.
class SceneLegend
{
public:
    SceneLegend(QCustomPlot &plot, QCPAxisRect *host);

    QCPLegend *legend() const { return m_plot.legend; }
    void update(const SceneModel &model);
    QStringList entries() const;

private:
    QCPGraph *entry(const QString &name, const QCPScatterStyle &scatter, const QPen &line = Qt::NoPen);
    void rebuild(const SceneModel &model);

    QCustomPlot &m_plot;
    QCPAxisRect *m_host;
    std::vector<QCPGraph *> m_entries;
    QString m_signature; ///< what the current entries describe
};

} // namespace swarm::ui
