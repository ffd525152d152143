#include "StreetPath.h"

#include <QLineF>

#include <algorithm>
#include <cmath>
#include <limits>

namespace patrol {

StreetPath::StreetPath(const std::vector<StreetFeature> &streets, double cellSize) : m_cellSize(cellSize)
{
    const double step = cellSize / 10.0;
    for (const StreetFeature &street : streets) {
        for (const std::vector<QPointF> &part : street.parts) {
            if (part.size() < 2)
                continue;
            Line line;
            line.points.push_back(part.front());
            line.along.push_back(0.0);
            for (size_t i = 1; i < part.size(); ++i) {
                const QPointF a = part[i - 1], b = part[i];
                const double length = QLineF(a, b).length();
                const int pieces = std::max(1, static_cast<int>(std::ceil(length / step)));
                for (int k = 1; k <= pieces; ++k) {
                    line.points.push_back(a + (b - a) * (double(k) / pieces));
                    line.along.push_back(line.along.back() + length / pieces);
                }
            }
            const int index = static_cast<int>(m_lines.size());
            quint64 last = std::numeric_limits<quint64>::max();
            for (const QPointF &p : line.points) {
                const quint64 k = key(cellOf(p));
                if (k == last)
                    continue;
                last = k;
                std::vector<int> &in = m_linesInCell[k];
                if (in.empty() || in.back() != index)
                    in.push_back(index);
            }
            m_lines.push_back(std::move(line));
        }
    }
}

quint64 StreetPath::key(CellIndex c)
{
    return (quint64(quint32(c.row)) << 32) | quint32(c.col);
}

CellIndex StreetPath::cellOf(QPointF p) const
{
    return {static_cast<int>(std::floor(p.y() / m_cellSize)), static_cast<int>(std::floor(p.x() / m_cellSize))};
}

bool StreetPath::inSquare(QPointF p, CellIndex c) const
{
    const double x0 = c.col * m_cellSize, y0 = c.row * m_cellSize;
    return p.x() >= x0 && p.x() <= x0 + m_cellSize && p.y() >= y0 && p.y() <= y0 + m_cellSize;
}

QPointF StreetPath::pointIn(CellIndex c) const
{
    const QPointF centreOfCell = centre(c);
    QPointF best = centreOfCell;
    double bestDistance = std::numeric_limits<double>::infinity();
    const auto in = m_linesInCell.find(key(c));
    if (in == m_linesInCell.end())
        return best;
    for (int index : in->second)
        for (const QPointF &p : m_lines[size_t(index)].points)
            if (inSquare(p, c) && QLineF(p, centreOfCell).length() < bestDistance) {
                bestDistance = QLineF(p, centreOfCell).length();
                best = p;
            }
    return best;
}

const std::vector<QPointF> &StreetPath::between(CellIndex a, CellIndex b) const
{
    const std::pair<quint64, quint64> pair(key(a), key(b));
    const auto found = m_cache.find(pair);
    if (found != m_cache.end())
        return found->second;
    std::vector<QPointF> best;
    double bestLength = std::numeric_limits<double>::infinity();
    const auto inA = m_linesInCell.find(key(a)), inB = m_linesInCell.find(key(b));
    if (inA != m_linesInCell.end() && inB != m_linesInCell.end()) {
        const QPointF ca = centre(a), cb = centre(b);
        for (int index : inA->second) {
            if (std::find(inB->second.begin(), inB->second.end(), index) == inB->second.end())
                continue;
            const Line &line = m_lines[size_t(index)];
            // The line's point nearest each centre, among its points inside that square.
            size_t ia = line.points.size(), ib = line.points.size();
            double da = std::numeric_limits<double>::infinity(), db = da;
            for (size_t i = 0; i < line.points.size(); ++i) {
                const QPointF &p = line.points[i];
                if (inSquare(p, a)) {
                    const double d = QLineF(p, ca).length();
                    if (d < da) {
                        da = d;
                        ia = i;
                    }
                }
                if (inSquare(p, b)) {
                    const double d = QLineF(p, cb).length();
                    if (d < db) {
                        db = d;
                        ib = i;
                    }
                }
            }
            if (ia == line.points.size() || ib == line.points.size())
                continue;
            const double length = std::abs(line.along[ib] - line.along[ia]);
            if (length >= bestLength)
                continue;
            bestLength = length;
            best.clear();
            if (ia <= ib)
                best.assign(line.points.begin() + qsizetype(ia), line.points.begin() + qsizetype(ib) + 1);
            else
                for (size_t i = ia + 1; i-- > ib;)
                    best.push_back(line.points[i]);
        }
    }
    // The densified points on straight stretches say nothing: only the turns are kept.
    std::vector<QPointF> simplified;
    for (size_t i = 0; i < best.size(); ++i) {
        if (i > 0 && i + 1 < best.size()) {
            const QPointF u = best[i] - best[i - 1], v = best[i + 1] - best[i];
            const double cross = u.x() * v.y() - u.y() * v.x();
            if (std::abs(cross) <= 1e-9 * (QLineF(best[i - 1], best[i]).length() * QLineF(best[i], best[i + 1]).length() + 1e-300))
                continue;
        }
        simplified.push_back(best[i]);
    }
    return m_cache.emplace(pair, std::move(simplified)).first->second;
}

} // namespace patrol
