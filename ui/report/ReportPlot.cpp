#include "report/ReportPlot.h"

#include "report/ReportStyle.h"

#include <algorithm>
#include <cmath>

namespace swarm::report {

namespace {
const QString kShadingLayer = QStringLiteral("shading");
} // namespace

/// QCustomPlot lays itself out only while painting; the report needs the axis rect sizes
/// before that (equal aspect), so expose the layout pass.
class ReportPlot::Canvas : public QCustomPlot
{
public:
    void layoutFor(QSize size)
    {
        setViewport(QRect(QPoint(0, 0), size));
        updateLayout();
    }
};

QPen solidPen(const QColor &color, double width)
{
    QPen pen(color, width);
    pen.setCapStyle(Qt::FlatCap);
    return pen;
}

QPen dashedPen(const QColor &color, double width)
{
    QPen pen(color, width, Qt::DashLine);
    pen.setCapStyle(Qt::FlatCap);
    return pen;
}

ReportPlot::ReportPlot(QSize size) : m_plot(std::make_unique<Canvas>()), m_size(size)
{
    QCustomPlot &p = *m_plot;
    p.setAntialiasedElements(QCP::aeAll); // print output: quality over speed
    p.setAutoAddPlottableToLegend(false);
    p.setBackground(Qt::white);
    p.setGeometry(QRect(QPoint(0, 0), size));
    p.addLayer(kShadingLayer, p.layer(QStringLiteral("grid")), QCustomPlot::limBelow);
    m_margins = new QCPMarginGroup(&p);

    QCPLegend *legend = p.legend;
    legend->setVisible(false);
    legend->setFont(style::legendFont());
    legend->setBorderPen(Qt::NoPen);
    legend->setBrush(Qt::NoBrush);
    // The item's text box is as tall as its icon: an icon at least one line high keeps the
    // descenders (g, p, _) of the last legend row inside the image.
    legend->setIconSize(26, QFontMetrics(style::legendFont()).height() + 2);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setRowSpacing(0);
    legend->setColumnSpacing(12);
}

ReportPlot::~ReportPlot() = default;

QCustomPlot &ReportPlot::plot() { return *m_plot; }

QCPAxisRect *ReportPlot::addRect(const QString &xLabel, const QString &yLabel)
{
    QCustomPlot &p = *m_plot;
    QCPAxisRect *rect = nullptr;
    if (m_rects.empty()) {
        rect = p.axisRect();
    } else {
        rect = new QCPAxisRect(&p);
        p.plotLayout()->addElement(static_cast<int>(m_rects.size()), 0, rect);
    }
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, m_margins);
    rect->setupFullAxesBox(true);
    for (QCPAxis *axis : rect->axes()) {
        axis->setTickLabelFont(style::tickFont());
        axis->setLabelFont(style::labelFont());
        axis->setBasePen(QPen(Qt::black, 1));
        axis->setTickPen(QPen(Qt::black, 1));
        axis->setSubTickPen(QPen(Qt::black, 1));
        axis->grid()->setPen(QPen(QColor(0xd0, 0xd0, 0xd0), 0.8, Qt::DotLine));
    }
    rect->axis(QCPAxis::atBottom)->setLabel(xLabel);
    rect->axis(QCPAxis::atLeft)->setLabel(yLabel);
    for (QCPAxis::AxisType type : {QCPAxis::atTop, QCPAxis::atRight})
        rect->axis(type)->setTickLabels(false);
    m_rects.push_back(rect);
    return rect;
}

QCPGraph *ReportPlot::addLine(QCPAxisRect *rect, const QString &name, const QPen &pen, const std::vector<double> &x,
                              const std::vector<double> &y)
{
    Q_ASSERT(x.size() == y.size());
    auto *graph = new QCPGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    graph->setPen(pen);
    graph->setName(name);
    graph->setData(QVector<double>(x.begin(), x.end()), QVector<double>(y.begin(), y.end()), true);
    if (!name.isEmpty())
        graph->addToLegend();
    return graph;
}

QCPCurve *ReportPlot::addCurve(QCPAxisRect *rect, const QString &name, const QPen &pen, const std::vector<double> &x,
                               const std::vector<double> &y)
{
    Q_ASSERT(x.size() == y.size());
    auto *curve = new QCPCurve(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    curve->setPen(pen);
    curve->setName(name);
    curve->setData(QVector<double>(x.begin(), x.end()), QVector<double>(y.begin(), y.end()));
    if (!name.isEmpty())
        curve->addToLegend();
    return curve;
}

QCPBars *ReportPlot::addBars(QCPAxisRect *rect, const QString &name, const QColor &color, const Histogram &histogram)
{
    auto *bars = new QCPBars(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    bars->setName(name);
    bars->setWidth(histogram.binWidth);
    bars->setPen(QPen(color.darker(130), 0.8));
    QColor fill = color;
    fill.setAlpha(170);
    bars->setBrush(fill);
    QVector<double> keys, values;
    for (std::size_t i = 0; i < histogram.counts.size(); ++i) {
        keys << histogram.centre(i);
        values << histogram.counts[i];
    }
    bars->setData(keys, values, true);
    if (!name.isEmpty())
        bars->addToLegend();
    return bars;
}

QCPGraph *ReportPlot::addSteps(QCPAxisRect *rect, const QString &name, const QColor &color, const Histogram &histogram,
                               bool percent, bool fill)
{
    double total = 0.0;
    for (double c : histogram.counts)
        total += c;
    const double factor = percent && total > 0.0 ? 100.0 / total : 1.0;
    // Closed outline: start and end at zero half a bin outside, so every bar has both edges.
    std::vector<double> keys, values;
    keys.push_back(histogram.lower - 0.5 * histogram.binWidth);
    values.push_back(0.0);
    for (std::size_t i = 0; i < histogram.counts.size(); ++i) {
        keys.push_back(histogram.centre(i));
        values.push_back(histogram.counts[i] * factor);
    }
    keys.push_back(histogram.centre(histogram.counts.size() - 1) + histogram.binWidth);
    values.push_back(0.0);
    QCPGraph *graph = addLine(rect, name, solidPen(color, 1.6), keys, values);
    graph->setLineStyle(QCPGraph::lsStepCenter);
    if (fill) {
        QColor brush = color;
        brush.setAlpha(40);
        graph->setBrush(brush);
    }
    return graph;
}

QCPGraph *ReportPlot::addMarkers(QCPAxisRect *rect, const QString &name, const QColor &color,
                                 QCPScatterStyle::ScatterShape shape, const std::vector<double> &x,
                                 const std::vector<double> &y)
{
    QCPGraph *graph = addLine(rect, name, QPen(color), x, y);
    graph->setLineStyle(QCPGraph::lsNone);
    graph->setScatterStyle(QCPScatterStyle(shape, color, color, 9));
    return graph;
}

void ReportPlot::addLegendSwatch(const QString &name, const QColor &color)
{
    // An empty bar plottable: the legend draws its brush as a coloured box.
    auto *bars = new QCPBars(m_rects.front()->axis(QCPAxis::atBottom), m_rects.front()->axis(QCPAxis::atLeft));
    bars->setName(name);
    bars->setPen(QPen(color.darker(140), 0.8));
    bars->setBrush(color);
    bars->addToLegend();
}

void ReportPlot::addLegendLine(const QString &name, const QPen &pen)
{
    auto *graph = new QCPGraph(m_rects.front()->axis(QCPAxis::atBottom), m_rects.front()->axis(QCPAxis::atLeft));
    graph->setName(name);
    graph->setPen(pen);
    graph->addToLegend();
}

namespace {

void placeOn(QCPItemPosition *position, QCPAxisRect *rect, QCPItemPosition::PositionType x,
             QCPItemPosition::PositionType y)
{
    position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    position->setAxisRect(rect);
    position->setTypeX(x);
    position->setTypeY(y);
}

} // namespace

void ReportPlot::shadeX(QCPAxisRect *rect, double from, double to, const QColor &color)
{
    auto *item = new QCPItemRect(m_plot.get());
    item->setClipAxisRect(rect);
    item->setLayer(kShadingLayer);
    for (QCPItemPosition *position : {item->topLeft, item->bottomRight})
        placeOn(position, rect, QCPItemPosition::ptPlotCoords, QCPItemPosition::ptAxisRectRatio);
    item->topLeft->setCoords(from, 0.0);
    item->bottomRight->setCoords(to, 1.0);
    item->setPen(Qt::NoPen);
    item->setBrush(color);
}

void ReportPlot::shadeRect(QCPAxisRect *rect, double x0, double y0, double x1, double y1, const QColor &color)
{
    auto *item = new QCPItemRect(m_plot.get());
    item->setClipAxisRect(rect);
    for (QCPItemPosition *position : {item->topLeft, item->bottomRight})
        placeOn(position, rect, QCPItemPosition::ptPlotCoords, QCPItemPosition::ptPlotCoords);
    item->topLeft->setCoords(x0, y1);
    item->bottomRight->setCoords(x1, y0);
    item->setPen(Qt::NoPen);
    item->setBrush(color);
}

void ReportPlot::verticalLine(QCPAxisRect *rect, double x, const QPen &pen)
{
    auto *line = new QCPItemStraightLine(m_plot.get());
    line->setClipAxisRect(rect);
    for (QCPItemPosition *position : {line->point1, line->point2})
        placeOn(position, rect, QCPItemPosition::ptPlotCoords, QCPItemPosition::ptAxisRectRatio);
    line->point1->setCoords(x, 0.0);
    line->point2->setCoords(x, 1.0);
    line->setPen(pen);
}

void ReportPlot::horizontalLine(QCPAxisRect *rect, double y, const QPen &pen)
{
    auto *line = new QCPItemStraightLine(m_plot.get());
    line->setClipAxisRect(rect);
    for (QCPItemPosition *position : {line->point1, line->point2})
        placeOn(position, rect, QCPItemPosition::ptAxisRectRatio, QCPItemPosition::ptPlotCoords);
    line->point1->setCoords(0.0, y);
    line->point2->setCoords(1.0, y);
    line->setPen(pen);
}

void ReportPlot::fitToData(QCPAxisRect *rect, bool includeZero)
{
    QCPRange keys, values;
    bool haveKeys = false, haveValues = false;
    for (QCPAbstractPlottable *plottable : rect->plottables()) {
        bool found = false;
        const QCPRange k = plottable->getKeyRange(found);
        if (found) {
            keys = haveKeys ? QCPRange(std::min(keys.lower, k.lower), std::max(keys.upper, k.upper)) : k;
            haveKeys = true;
        }
        const QCPRange v = plottable->getValueRange(found);
        if (found) {
            values = haveValues ? QCPRange(std::min(values.lower, v.lower), std::max(values.upper, v.upper)) : v;
            haveValues = true;
        }
    }
    if (!haveKeys)
        keys = QCPRange(0.0, 1.0);
    if (!haveValues)
        values = QCPRange(0.0, 1.0);
    if (!(keys.size() > 0.0))
        keys = QCPRange(keys.lower - 0.5, keys.upper + 0.5);
    // A (nearly) constant series, e.g. a period on a simulation's virtual clock, still gets a
    // range whose ticks six significant digits tell apart.
    const double magnitude = std::max(std::abs(values.lower), std::abs(values.upper));
    if (values.size() <= 1e-6 * magnitude || !(values.size() > 0.0)) {
        const double half = std::max(0.05 * magnitude, 1e-6);
        values = QCPRange(values.center() - half, values.center() + half);
    } else if (values.size() < 1e-4 * magnitude) {
        const double half = 0.5e-4 * magnitude;
        values = QCPRange(values.center() - half, values.center() + half);
    }
    if (includeZero) {
        values.lower = std::min(values.lower, 0.0);
        values.upper = std::max(values.upper, 0.0);
    }
    const double margin = 0.05 * values.size();
    values = QCPRange(values.lower - (includeZero && values.lower >= 0.0 ? 0.0 : margin), values.upper + margin);
    rect->axis(QCPAxis::atBottom)->setRange(keys);
    rect->axis(QCPAxis::atLeft)->setRange(values);
}

void ReportPlot::shareKeyRange()
{
    if (m_rects.empty())
        return;
    QCPRange all = m_rects.front()->axis(QCPAxis::atBottom)->range();
    for (QCPAxisRect *rect : m_rects) {
        const QCPRange r = rect->axis(QCPAxis::atBottom)->range();
        all = QCPRange(std::min(all.lower, r.lower), std::max(all.upper, r.upper));
    }
    for (QCPAxisRect *rect : m_rects)
        rect->axis(QCPAxis::atBottom)->setRange(all);
}

void ReportPlot::setEqualAspect(QCPAxisRect *rect) { m_equalAspect.push_back(rect); }

Figure ReportPlot::render(const QString &captionHtml)
{
    Canvas &p = *m_plot;
    QCPLegend *legend = p.legend;
    if (legend->itemCount() > 0) {
        // Its own row below the axis rects; as many columns as the longest entry allows.
        int widest = 0;
        const QFontMetrics metrics(style::legendFont());
        for (int i = 0; i < legend->itemCount(); ++i) {
            if (auto *item = qobject_cast<QCPPlottableLegendItem *>(legend->item(i)))
                widest = std::max(widest, metrics.horizontalAdvance(item->plottable()->name()));
        }
        const int columnWidth = widest + legend->iconSize().width() + legend->iconTextPadding() + legend->columnSpacing();
        const int columns = std::clamp((m_size.width() - 20) / std::max(columnWidth, 1), 1, 8);
        legend->setWrap(columns);
        legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
        legend->setVisible(true);
        const int row = p.plotLayout()->rowCount();
        p.plotLayout()->addElement(row, 0, legend);
        p.plotLayout()->setRowStretchFactor(row, 0.001);
        legend->setMargins(QMargins(10, 0, 10, 8));
    }

    p.layoutFor(m_size);
    for (QCPAxisRect *rect : m_equalAspect) {
        // Twice: the first pass may change the tick label widths and with them the rect.
        for (int pass = 0; pass < 2; ++pass) {
            QCPAxis *x = rect->axis(QCPAxis::atBottom);
            QCPAxis *y = rect->axis(QCPAxis::atLeft);
            const double metresPerPixel = std::max(x->range().size() / std::max(rect->width(), 1),
                                                   y->range().size() / std::max(rect->height(), 1));
            x->setRange(x->range().center(), metresPerPixel * rect->width(), Qt::AlignCenter);
            y->setRange(y->range().center(), metresPerPixel * rect->height(), Qt::AlignCenter);
            p.layoutFor(m_size);
        }
    }

    Figure figure;
    figure.size = m_size;
    figure.image = p.toPixmap(m_size.width(), m_size.height(), style::kRenderScale).toImage();
    figure.caption = captionHtml;
    return figure;
}

} // namespace swarm::report
