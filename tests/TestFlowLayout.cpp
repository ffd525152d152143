// FlowLayout on fixed-size items: where each one goes at a given width, the height that width
// needs, and the minimum it asks of its parent, all worked out by hand below.
#include "FlowLayout.h"

#include <QTest>
#include <QWidget>

using namespace patrol;

namespace {

// Items of 50 x 20, 70 x 30 and 40 x 20 px, 10 px apart, no margins.
struct Fixture
{
    QWidget parent;
    FlowLayout *layout = new FlowLayout(&parent);
    QList<QWidget *> items;

    Fixture()
    {
        layout->setContentsMargins(0, 0, 0, 0);
        layout->setSpacing(10);
        for (const QSize size : {QSize(50, 20), QSize(70, 30), QSize(40, 20)}) {
            auto *item = new QWidget(&parent);
            item->setFixedSize(size);
            layout->addWidget(item);
            items << item;
        }
    }
};

} // namespace

class TestFlowLayout : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void placesItemsInRows_data();
    void placesItemsInRows();
    void minimumIsTheLargestItem();
    void prefersOneRow();
};

void TestFlowLayout::placesItemsInRows_data()
{
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("hidden"); // an item hidden before the layout, -1: none
    QTest::addColumn<QList<QRect>>("geometries"); // of the items, hidden ones as they were
    QTest::addColumn<int>("height");
    // 50 + 10 + 70 + 10 + 40 = 180 px: one row 30 px high, the 20 px items centred in it.
    QTest::newRow("one row") << 200 << -1 << QList<QRect>{{0, 5, 50, 20}, {60, 0, 70, 30}, {140, 5, 40, 20}} << 30;
    QTest::newRow("exactly one row") << 180 << -1 << QList<QRect>{{0, 5, 50, 20}, {60, 0, 70, 30}, {140, 5, 40, 20}} << 30;
    // 179 px: the third ends at 180, so it starts the second row, 30 + 10 px down.
    QTest::newRow("two rows") << 179 << -1 << QList<QRect>{{0, 5, 50, 20}, {60, 0, 70, 30}, {0, 40, 40, 20}} << 60;
    // 60 px: one item a row (the 70 px one overflows at its minimum): rows of 20, 30 and 20 px.
    QTest::newRow("one a row") << 60 << -1 << QList<QRect>{{0, 0, 50, 20}, {0, 30, 70, 30}, {0, 70, 40, 20}} << 90;
    // A hidden item takes no room: 50 + 10 + 40 = 100 px fit 100.
    QTest::newRow("hidden item") << 100 << 1 << QList<QRect>{{0, 0, 50, 20}, {}, {60, 0, 40, 20}} << 20;
}

void TestFlowLayout::placesItemsInRows()
{
    QFETCH(int, width);
    QFETCH(int, hidden);
    QFETCH(QList<QRect>, geometries);
    QFETCH(int, height);
    Fixture f;
    for (QWidget *item : f.items)
        item->setGeometry(QRect()); // not yet placed
    if (hidden >= 0)
        f.items[hidden]->hide();
    QVERIFY(f.layout->hasHeightForWidth());
    QCOMPARE(f.layout->heightForWidth(width), height);
    f.layout->setGeometry(QRect(0, 0, width, height));
    for (int i = 0; i < f.items.size(); ++i)
        if (i != hidden)
            QCOMPARE(f.items[i]->geometry(), geometries[i]);
}

void TestFlowLayout::minimumIsTheLargestItem()
{
    // The widest (70) and tallest (30) item, plus the margins: what the parent is held to.
    Fixture f;
    QCOMPARE(f.layout->minimumSize(), QSize(70, 30));
    f.layout->setContentsMargins(5, 6, 7, 8);
    QCOMPARE(f.layout->minimumSize(), QSize(70 + 12, 30 + 14));
    QCOMPARE(f.parent.minimumSizeHint().width(), 70 + 12);
    // A row at the minimum width: one item a row, as "one a row" above, inside the margins.
    QCOMPARE(f.layout->heightForWidth(82), 6 + 20 + 10 + 30 + 10 + 20 + 8);
}

void TestFlowLayout::prefersOneRow()
{
    Fixture f;
    QCOMPARE(f.layout->sizeHint(), QSize(180, 30));
}

QTEST_MAIN(TestFlowLayout)
#include "TestFlowLayout.moc"
