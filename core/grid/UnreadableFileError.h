#pragma once

#include "PatrolError.h"

namespace patrol {

// A file that no GDAL driver can open. The GUI words it in the user's language from its parts
// (the path and GDAL's own reason, which may be empty) instead of showing the English message.
class UnreadableFileError : public PatrolError
{
public:
    UnreadableFileError(const QString &message, const QString &path, const QString &gdalReason)
        : PatrolError(message), m_path(path), m_gdalReason(gdalReason)
    {
    }

    const QString &path() const { return m_path; }
    const QString &gdalReason() const { return m_gdalReason; }

private:
    QString m_path;
    QString m_gdalReason;
};

} // namespace patrol
