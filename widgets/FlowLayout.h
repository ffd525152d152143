#pragma once

#include <QLayout>
#include <QList>

namespace patrol {

// Lays its items out left to right and starts a new row where the next one would not fit the
// width (as words in a paragraph), so that a row of buttons in a narrow dock wraps instead of
// setting the dock's minimum width. Its minimum width is that of its widest item; its height
// follows the width (heightForWidth), which a QScrollArea and the box layouts honour.
class FlowLayout : public QLayout
{
public:
    explicit FlowLayout(QWidget *parent = nullptr);
    ~FlowLayout() override;

    void addItem(QLayoutItem *item) override;
    // A group that stays together on one line (a label and its field).
    void addLayout(QLayout *layout);
    int count() const override;
    QLayoutItem *itemAt(int index) const override;
    QLayoutItem *takeAt(int index) override;

    Qt::Orientations expandingDirections() const override;
    bool hasHeightForWidth() const override;
    int heightForWidth(int width) const override;
    QSize minimumSize() const override;
    QSize sizeHint() const override;
    void setGeometry(const QRect &rect) override;

private:
    // Places the items in rect (or only measures when apply is false); returns the height used.
    int arrange(const QRect &rect, bool apply) const;
    int horizontalGap() const;
    int verticalGap() const;

    QList<QLayoutItem *> m_items;
};

} // namespace patrol
