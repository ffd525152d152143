#pragma once

#include <QString>

namespace patrol::studio {

// Where a file dialog opens: the folder last chosen in a dialog of the same purpose (kept in
// QSettings, so across sessions too), else the project's folder, else the home folder. An
// analyst's files live beside the project, and the process's working folder is rarely where
// they are. Every open, save and folder dialog of the studio asks here and tells its choice.
class FileDialogFolder
{
public:
    // The open project's folder (the session sets it whenever the project path changes); empty:
    // an untitled project.
    static void setProjectFolder(const QString &folder);
    static QString projectFolder();

    // The folder a dialog for `purpose` ("streets", "exportMap", ...) opens in; it exists.
    static QString start(const QString &purpose);
    // A suggested file in that folder.
    static QString startFile(const QString &purpose, const QString &fileName);
    // The file or folder the user chose; empty (canceled): nothing changes.
    static void remember(const QString &purpose, const QString &chosen);
};

} // namespace patrol::studio
