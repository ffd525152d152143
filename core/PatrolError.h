#pragma once

#include <QString>
#include <stdexcept>

namespace patrol {

// The one exception type core throws for bad input. The message names the file or flag, the field
// and what was expected, so the CLI and the GUI can show it as it is.
class PatrolError : public std::runtime_error
{
public:
    explicit PatrolError(const QString &message)
        : std::runtime_error(message.toStdString()), m_message(message)
    {
    }

    const QString &message() const { return m_message; }

private:
    QString m_message;
};

} // namespace patrol
