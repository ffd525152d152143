#pragma once

#include <QByteArray>

#include <cstdio>

namespace patrol::cli {

// Draws a progress bar with a label on a terminal (stderr); does nothing when disabled (not a tty).
class ProgressBar
{
public:
    ProgressBar(bool enabled, const char *label) : m_enabled(enabled), m_label(label) {}
    ~ProgressBar() { finish(); }
    ProgressBar(const ProgressBar &) = delete;
    ProgressBar &operator=(const ProgressBar &) = delete;

    void draw(double percent)
    {
        if (!m_enabled)
            return;
        const int width = 30;
        const int filled = static_cast<int>(percent / 100.0 * width + 0.5);
        std::fprintf(stderr, "\r%s [%s%s] %3d%%", m_label, QByteArray(filled, '#').constData(), QByteArray(width - filled, '.').constData(),
                     static_cast<int>(percent + 0.5));
        std::fflush(stderr);
        m_drawn = true;
    }
    void finish()
    {
        if (m_drawn)
            std::fprintf(stderr, "\r%60s\r", "");
        m_drawn = false;
    }

private:
    bool m_enabled;
    const char *m_label;
    bool m_drawn = false;
};

} // namespace patrol::cli
