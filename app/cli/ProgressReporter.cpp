#include "ProgressReporter.h"

#include "Interrupts.h"

#include <QTextStream>

#include <algorithm>
#include <cmath>

namespace swarm::cli {

ProgressReporter::ProgressReporter(bool bar, bool elapsed) : m_bar(bar), m_elapsed(elapsed)
{
    m_clock.start();
    m_thread = std::thread([this] { loop(); });
}

void ProgressReporter::set(double fraction)
{
    m_permille.store(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000.0)), std::memory_order_relaxed);
}

void ProgressReporter::setLabel(const QString &label)
{
    const std::lock_guard lock(m_mutex);
    m_label = label;
}

void ProgressReporter::finish()
{
    if (!m_thread.joinable())
        return;
    {
        const std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    m_thread.join();
}

void ProgressReporter::loop()
{
    std::unique_lock lock(m_mutex);
    for (;;) {
        const bool stopping = m_stop;
        lock.unlock();
        report(stopping);
        lock.lock();
        if (stopping)
            return;
        m_wake.wait_for(lock, std::chrono::milliseconds(100), [this] { return m_stop; });
    }
}

void ProgressReporter::report(bool last)
{
    QTextStream err(stderr);
    const int interrupts = interruptCount();
    if (interrupts > m_noticed) {
        if (m_drawn)
            err << '\n';
        m_drawn = false;
        err << (interrupts == 1 ? "swarmstation-cli: interrupted: landing every drone (Ctrl-C again stops the motors)\n"
                                : "swarmstation-cli: interrupted again: emergency stop\n");
        m_noticed = interrupts;
    }
    if (!m_bar)
        return;
    const int permille = m_permille.load(std::memory_order_relaxed);
    QString label;
    {
        const std::lock_guard lock(m_mutex);
        label = m_label;
    }
    if (permille / 10 != m_shown / 10 || label != m_labelShown || !m_drawn || last) {
        constexpr int width = 30;
        const int filled = permille * width / 1000;
        err << QStringLiteral("\r[%1%2] %3 %")
                   .arg(QString(filled, QLatin1Char('#')), QString(width - filled, QLatin1Char(' ')))
                   .arg(permille / 10, 3);
        if (m_elapsed)
            err << QStringLiteral("  %1 s").arg(static_cast<double>(m_clock.elapsed()) / 1000.0, 5, 'f', 1);
        if (!label.isEmpty() || !m_labelShown.isEmpty()) {
            // Pad over a longer previous label; "\x1b[K" would not do on every terminal.
            err << QStringLiteral("  %1").arg(label, -static_cast<int>(std::max(label.size(), m_labelShown.size())));
        }
        err.flush();
        m_shown = permille;
        m_labelShown = label;
        m_drawn = true;
    }
    if (last && m_drawn)
        err << '\n';
}

} // namespace swarm::cli
