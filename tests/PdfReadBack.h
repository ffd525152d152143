#pragma once

// Reads a written PDF back with poppler-utils (scripts/packages.txt installs it), independently
// of the writer: its page count and its text.

#include <QProcess>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

namespace patrol::test {

// A tool's standard output; empty when it fails or takes over a minute.
inline QString toolOutput(const QString &program, const QStringList &arguments)
{
    QProcess p;
    p.start(program, arguments);
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return QString();
    return QString::fromUtf8(p.readAllStandardOutput());
}

// pdfinfo's "Pages:"; −1 when it cannot tell.
inline int pdfPages(const QString &pdf)
{
    const QString info = toolOutput(QStringLiteral("pdfinfo"), {pdf});
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("^Pages:\\s+(\\d+)"), QRegularExpression::MultilineOption).match(info);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

// The text as pdftotext -layout lines it up, white space simplified.
inline QString pdfLayoutText(const QString &pdf)
{
    return toolOutput(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")}).simplified();
}

} // namespace patrol::test
