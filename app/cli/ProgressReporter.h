#pragma once

#include <QElapsedTimer>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace swarm::cli {

/// The progress bar on stderr of `simulate` and `study`, and the Ctrl-C notices (Interrupts.h),
/// drawn from its own thread: in real time the progress callback runs on the engine thread,
/// which must never wait on a terminal (docs/architecture.md, Threads). set() only stores an
/// atomic; setLabel() takes a short lock.
class ProgressReporter
{
public:
    /// `bar`: draw it (stderr is a terminal); `elapsed`: show the wall seconds since the start.
    ProgressReporter(bool bar, bool elapsed);
    ~ProgressReporter() { finish(); }
    ProgressReporter(const ProgressReporter &) = delete;
    ProgressReporter &operator=(const ProgressReporter &) = delete;

    void set(double fraction);
    /// Text after the bar (the study's current cell and time left).
    void setLabel(const QString &label);
    /// Draws the last state and stops the thread.
    void finish();

private:
    void loop();
    void report(bool last);

    const bool m_bar;
    const bool m_elapsed;
    QElapsedTimer m_clock;
    std::atomic<int> m_permille{0};
    std::mutex m_mutex; ///< guards m_stop and m_label
    std::condition_variable m_wake;
    bool m_stop = false;
    QString m_label;
    std::thread m_thread;
    // Reporter-thread state.
    int m_shown = -1;
    QString m_labelShown;
    int m_noticed = 0;
    bool m_drawn = false;
};

} // namespace swarm::cli
