// The Replay dock's observation box on its own: every entry's two numbers fit inside the entry
// (clear of the own cell's outline) and contrast with its fill, and the caption under the grid
// says which number is which.

#include "MapRenderer.h"
#include "studio/ObservationBoxWidget.h"

#include <QFontMetricsF>
#include <QImage>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace patrol;
using namespace patrol::studio;

class TestObservationBoxWidget : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void numbersFitAndContrast_data();
    void numbersFitAndContrast();
    void captionIsDrawnUnderTheGrid();
};

namespace {

// WCAG 2 contrast ratio of two colours.
double contrast(const QColor &a, const QColor &b)
{
    const auto luminance = [](const QColor &c) {
        const auto channel = [](double v) { return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
        return 0.2126 * channel(c.redF()) + 0.7152 * channel(c.greenF()) + 0.0722 * channel(c.blueF());
    };
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

// A (2L+1)² window whose crimes climb from 0 to `peak` over the entries, a few of them
// auxiliary (−1) or no cell (−2); the centre holds the peak, with three-digit visits.
void fillWindow(int side, float peak, std::vector<float> &crimes, std::vector<float> &visits)
{
    crimes.assign(static_cast<size_t>(side * side), 0.0f);
    visits.assign(crimes.size(), 0.0f);
    for (size_t k = 0; k < crimes.size(); ++k) {
        crimes[k] = std::round(peak * static_cast<float>(k) / static_cast<float>(crimes.size() - 1));
        visits[k] = static_cast<float>(k % 7);
    }
    crimes[0] = -2.0f;
    crimes[1] = -1.0f;
    const size_t centre = crimes.size() / 2;
    crimes[centre] = peak;
    visits[centre] = 125.0f;
}

} // namespace

void TestObservationBoxWidget::numbersFitAndContrast_data()
{
    QTest::addColumn<int>("side");
    QTest::addColumn<int>("width");
    QTest::addColumn<float>("peak");
    // The greedy's L = 6 box in a laptop's 330 px dock (the case that was cut off), a trained
    // policy's L = 3, and a wide dock.
    QTest::newRow("13 x 13 in 330 px") << 13 << 316 << 240.0f;
    QTest::newRow("13 x 13 in 250 px") << 13 << 250 << 99.0f;
    QTest::newRow("7 x 7 in 316 px") << 7 << 316 << 575.0f;
    QTest::newRow("7 x 7 in 600 px") << 7 << 600 << 12.0f;
}

void TestObservationBoxWidget::numbersFitAndContrast()
{
    QFETCH(int, side);
    QFETCH(int, width);
    QFETCH(float, peak);
    ObservationBoxWidget box;
    std::vector<float> crimes, visits;
    fillWindow(side, peak, crimes, visits);
    box.setWindow(side, side, crimes, visits);
    box.resize(width, box.heightForWidth(width));
    const QFontMetricsF metrics(box.cellFont());
    for (int row = 0; row < side; ++row) {
        for (int col = 0; col < side; ++col) {
            const float c = crimes[static_cast<size_t>(box.valueIndex(row, col))];
            if (c == -2.0f)
                continue; // hatched, no text
            const QRectF cell = box.cellRect(row, col);
            const QRectF room = cell.adjusted(ObservationBoxWidget::kTextInset, ObservationBoxWidget::kTextInset, -ObservationBoxWidget::kTextInset,
                                              -ObservationBoxWidget::kTextInset);
            const QRectF text = metrics.boundingRect(room, Qt::AlignCenter, box.cellText(row, col));
            QVERIFY2(room.adjusted(-0.5, -0.5, 0.5, 0.5).contains(text),
                     qPrintable(QStringLiteral("entry (%1, %2) \"%3\": text %4x%5 in %6x%7")
                                    .arg(row)
                                    .arg(col)
                                    .arg(box.cellText(row, col))
                                    .arg(text.width())
                                    .arg(text.height())
                                    .arg(room.width())
                                    .arg(room.height())));
            // The fill as the map colours it (grey for an auxiliary cell), and the text against it.
            const QColor fill = c == -1.0f ? QColor(0xc8, 0xc8, 0xc8) : MapRenderer::heatColour(c, peak, false);
            QVERIFY2(contrast(box.textColour(row, col), fill) >= 4.5,
                     qPrintable(QStringLiteral("entry (%1, %2): contrast %3").arg(row).arg(col).arg(contrast(box.textColour(row, col), fill))));
        }
    }
    // The grid and the caption do not overlap, and both are inside the widget.
    QVERIFY(box.cellRect(side - 1, side - 1).bottom() <= box.captionRect().top() + 1e-9);
    QVERIFY(QRectF(box.rect()).contains(box.captionRect()));
}

void TestObservationBoxWidget::captionIsDrawnUnderTheGrid()
{
    ObservationBoxWidget box;
    std::vector<float> crimes, visits;
    fillWindow(7, 20.0f, crimes, visits);
    box.setWindow(7, 7, crimes, visits);
    box.resize(300, box.heightForWidth(300));
    QVERIFY(box.captionText().contains(QStringLiteral("visits")));
    QVERIFY(box.captionText().contains(QStringLiteral("crimes")));
    // Text pixels (the palette's text colour, not the window's) in the caption's strip.
    const QImage image = box.grab().toImage();
    const QRect strip = box.captionRect().toAlignedRect().intersected(image.rect());
    const QColor background = box.palette().window().color();
    int inked = 0;
    for (int y = strip.top(); y <= strip.bottom(); ++y)
        for (int x = strip.left(); x <= strip.right(); ++x)
            inked += image.pixelColor(x, y) != background ? 1 : 0;
    QVERIFY2(inked > 50, qPrintable(QString::number(inked)));
}

QTEST_MAIN(TestObservationBoxWidget)
#include "TestObservationBoxWidget.moc"
