#pragma once

#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QString>
#include <QStringView>

#include <stdexcept>

// Where the tests find their data. The folders are read at run time from test-paths.txt beside
// the test executables (written by CMake), not compiled in: a compiled-in absolute path would make
// every test unit of one clone a cache miss in another.
namespace TestPaths {

inline QString folder(const QString &key)
{
    static const QHash<QString, QString> folders = [] {
        const QString file = QFileInfo(QStringLiteral("/proc/self/exe")).canonicalPath() + QStringLiteral("/test-paths.txt");
        QFile in(file);
        if (!in.open(QIODevice::ReadOnly | QIODevice::Text))
            throw std::runtime_error("cannot read " + file.toStdString() + ": " + in.errorString().toStdString());
        QHash<QString, QString> read;
        while (!in.atEnd()) {
            const QString line = QString::fromUtf8(in.readLine()).trimmed();
            const qsizetype equals = line.indexOf(QLatin1Char('='));
            if (equals > 0)
                read.insert(line.left(equals), line.mid(equals + 1));
        }
        return read;
    }();
    const auto found = folders.constFind(key);
    if (found == folders.cend())
        throw std::runtime_error("test-paths.txt has no " + key.toStdString());
    return *found;
}

// Committed fixtures (tests/data).
inline QString testData(QStringView rest = {}) { QString path = folder(QStringLiteral("test_data")); path += rest; return path; }
// The sample data fetched by scripts/setup.sh (data/samples).
inline QString sampleData(QStringView rest = {}) { QString path = folder(QStringLiteral("sample_data")); path += rest; return path; }
// The source tree's resources/ folder.
inline QString resources(QStringView rest = {}) { QString path = folder(QStringLiteral("resources")); path += rest; return path; }
inline QString sourceDir(QStringView rest = {}) { QString path = folder(QStringLiteral("source_dir")); path += rest; return path; }
// The built programs (patrol, patrol-studio).
inline QString binaryDir(QStringView rest = {}) { QString path = folder(QStringLiteral("binary_dir")); path += rest; return path; }
inline QString buildDir(QStringView rest = {}) { QString path = folder(QStringLiteral("build_dir")); path += rest; return path; }

} // namespace TestPaths
