#pragma once

#include <QColor>
#include <QFont>
#include <QWidget>

#include <vector>

namespace patrol::studio {

// A patrol's observation window (model-spec §3.2–3.3) drawn as a small north-up grid: each entry
// shows its CRIMES value (round(σ/vis), top) and its VISITS value (bottom), coloured by the crimes
// value; "no cell" (−2) is hatched, auxiliary cells (−1) are grey, and the patrol's own cell (the
// centre) is outlined. A caption under the grid says which number is which, since a class sees
// the box without its tooltip.
class ObservationBoxWidget : public QWidget
{
    Q_OBJECT
public:
    explicit ObservationBoxWidget(QWidget *parent = nullptr);

    // rows × cols values, row-major, as the environment writes them; southFirst for the full
    // observation (L < 0), whose rows run south to north (drawn flipped, north up).
    void setWindow(int rows, int cols, std::vector<float> crimes, std::vector<float> visits, bool southFirst = false);
    void clear();

    int rows() const { return m_rows; }
    int cols() const { return m_cols; }
    const std::vector<float> &crimes() const { return m_crimes; }
    const std::vector<float> &visits() const { return m_visits; }
    // The text drawn in the entry at screen row `row` (0 = north) and column `col` (0 = west):
    // "crimes\nvisits", "—" for no cell, "aux" for an auxiliary one.
    QString cellText(int row, int col) const;
    // Index into crimes()/visits() of that screen entry.
    int valueIndex(int row, int col) const;

    // What the two numbers are, drawn under the grid.
    QString captionText() const;
    // The screen rectangle of an entry, the font of its numbers and their colour (black or white,
    // whichever contrasts more with the entry's fill).
    QRectF cellRect(int row, int col) const;
    QRectF captionRect() const;
    QFont cellFont() const;
    QColor textColour(int row, int col) const;
    // The inset inside an entry's border that its text keeps clear of (the own cell's outline).
    static constexpr double kTextInset = 3.0;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return {120, 120}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    struct Layout
    {
        double cell = 0.0;
        QPointF origin;
    };
    Layout layout() const;
    int captionHeight() const;
    QColor fillColour(int row, int col) const;

    int m_rows = 0, m_cols = 0;
    bool m_southFirst = false;
    std::vector<float> m_crimes, m_visits;
    float m_maxCrimes = 1.0f; // the colour ramp's top: the largest crimes value of the window, at least 1
};

} // namespace patrol::studio
