#pragma once

// libFuzzer harness support: each input is written to a file (the readers take paths) in a
// per-process folder under /dev/shm (RAM, so a fuzzing run does not wear the disk).

#include "PatrolError.h"

#include <QByteArray>
#include <QDir>
#include <QString>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <unistd.h>

namespace patrol::fuzz {

inline QString writeInput(const uint8_t *data, size_t size, const char *name)
{
    static const QString folder = [] {
        const QString dir = QStringLiteral("/dev/shm/patrol-fuzz-%1").arg(::getpid());
        QDir().mkpath(dir);
        return dir;
    }();
    const QString path = folder + QLatin1Char('/') + QLatin1String(name);
    std::FILE *f = std::fopen(path.toLocal8Bit().constData(), "wb");
    if (!f)
        std::abort();
    if (size > 0 && std::fwrite(data, 1, size, f) != size)
        std::abort();
    std::fclose(f);
    return path;
}

// A reader may refuse any input with a PatrolError (that is its contract); any other exception
// escaping it is a finding, reported as a crash.
template<typename Read>
void expectOnlyPatrolErrors(Read &&read)
{
    try {
        read();
    } catch (const PatrolError &) {
    } catch (const std::exception &e) {
        std::fprintf(stderr, "a reader threw something other than PatrolError: %s\n", e.what());
        std::abort();
    }
}

} // namespace patrol::fuzz
