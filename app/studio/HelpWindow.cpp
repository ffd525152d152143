#include "HelpWindow.h"

#include "DataPaths.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QVBoxLayout>

namespace patrol::studio {

HelpWindow::HelpWindow(QWidget *parent)
    : QWidget(parent, Qt::Window)
{
    setObjectName(QStringLiteral("HelpWindow"));
    setWindowTitle(tr("PatrolStudio User Guide"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_browser = new QTextBrowser(this);
    // Links to the web open in the system browser; the guide itself needs no network.
    m_browser->setOpenExternalLinks(true);
    layout->addWidget(m_browser);
    resize(900, 760);
    load(DataPaths::userGuidePath());
}

bool HelpWindow::load(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        m_browser->setHtml(tr("<p>The user guide is not installed: %1 cannot be read.</p>").arg(QDir::toNativeSeparators(path).toHtmlEscaped()));
        return false;
    }
    // The screenshots are named relative to the guide ("docs/screenshot-studio.png").
    m_browser->setSearchPaths({QFileInfo(path).absolutePath()});
    m_browser->setMarkdown(QString::fromUtf8(file.readAll()));
    // The screenshots are 1500 px wide: shown at most kImageWidth wide (the height follows), so
    // the guide reads without scrolling sideways.
    QTextCursor cursor(m_browser->document());
    for (QTextBlock block = m_browser->document()->begin(); block.isValid(); block = block.next())
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextFragment fragment = it.fragment();
            QTextImageFormat image = fragment.charFormat().toImageFormat();
            if (!image.isValid())
                continue;
            const QImage picture = m_browser->loadResource(QTextDocument::ImageResource, QUrl(image.name())).value<QImage>();
            const QImage fromData = picture.isNull() ? QImage::fromData(m_browser->loadResource(QTextDocument::ImageResource, QUrl(image.name())).toByteArray()) : picture;
            if (fromData.isNull() || fromData.width() <= kImageWidth)
                continue;
            image.setWidth(kImageWidth);
            image.setHeight(double(kImageWidth) * fromData.height() / fromData.width());
            cursor.setPosition(fragment.position());
            cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
            cursor.setCharFormat(image);
        }
    return true;
}

} // namespace patrol::studio
