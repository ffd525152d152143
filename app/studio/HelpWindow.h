#pragma once

#include <QWidget>

class QTextBrowser;

namespace patrol::studio {

// Help › User Guide: the README's user guide, read offline from the copy installed beside the
// program (share/patrolstudio/README.md, DataPaths::userGuidePath) and rendered from its Markdown
// (QTextDocument::setMarkdown), with the screenshots it shows (share/patrolstudio/docs). Debian
// ships no Markdown tool the build could rely on, so the studio renders it itself.
class HelpWindow : public QWidget
{
    Q_OBJECT
public:
    static constexpr int kImageWidth = 820;

    explicit HelpWindow(QWidget *parent = nullptr);

    // Reads the guide (again); false, with a message in the window, when it is not installed.
    bool load(const QString &path);
    QTextBrowser *browser() const { return m_browser; }

private:
    QTextBrowser *m_browser = nullptr;
};

} // namespace patrol::studio
