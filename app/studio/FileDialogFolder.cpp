#include "FileDialogFolder.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace patrol::studio {

namespace {

QString &projectFolderRef()
{
    static QString folder;
    return folder;
}

QString settingsKey(const QString &purpose)
{
    return QStringLiteral("fileDialogs/%1").arg(purpose);
}

} // namespace

void FileDialogFolder::setProjectFolder(const QString &folder)
{
    projectFolderRef() = folder;
}

QString FileDialogFolder::projectFolder()
{
    return projectFolderRef();
}

QString FileDialogFolder::start(const QString &purpose)
{
    const QString remembered = QSettings().value(settingsKey(purpose)).toString();
    if (!remembered.isEmpty() && QFileInfo(remembered).isDir())
        return remembered;
    const QString project = projectFolderRef();
    if (!project.isEmpty() && QFileInfo(project).isDir())
        return project;
    return QDir::homePath();
}

QString FileDialogFolder::startFile(const QString &purpose, const QString &fileName)
{
    return QDir(start(purpose)).filePath(fileName);
}

void FileDialogFolder::remember(const QString &purpose, const QString &chosen)
{
    if (chosen.isEmpty())
        return;
    const QFileInfo info(chosen);
    const QString folder = info.isDir() ? info.absoluteFilePath() : info.absolutePath();
    QSettings().setValue(settingsKey(purpose), folder);
}

} // namespace patrol::studio
