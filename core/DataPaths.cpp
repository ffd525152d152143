#include "DataPaths.h"

#include <QCoreApplication>
#include <QDir>

namespace patrol {

QString DataPaths::sharedDataDir()
{
    return QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../share/patrolstudio"));
}

QString DataPaths::sampleDataDir()
{
    return sharedDataDir() + QStringLiteral("/samples/mesa");
}

QString DataPaths::sampleProjectPath()
{
    return sampleDataDir() + QStringLiteral("/mesa.patrolproj");
}

QString DataPaths::benchmarkCellsPath()
{
    return sampleDataDir() + QStringLiteral("/mesa-cells.jsonl");
}

QString DataPaths::userGuidePath()
{
    return sharedDataDir() + QStringLiteral("/README.md");
}

} // namespace patrol
