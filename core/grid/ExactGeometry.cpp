#include "ExactGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace patrol::exact {

namespace {

// Error-free transformations (Shewchuk, "Adaptive Precision Floating-Point Arithmetic").
inline void twoSum(double a, double b, double &sum, double &error)
{
    sum = a + b;
    const double bVirtual = sum - a;
    const double aVirtual = sum - bVirtual;
    error = (a - aVirtual) + (b - bVirtual);
}

inline void twoDiff(double a, double b, double &diff, double &error)
{
    diff = a - b;
    const double bVirtual = a - diff;
    const double aVirtual = diff + bVirtual;
    error = (a - aVirtual) + (bVirtual - b);
}

inline void twoProduct(double a, double b, double &product, double &error)
{
    product = a * b;
    error = std::fma(a, b, -product);
}

// Exact sign of the sum of n doubles: grows a non-overlapping expansion, then reads the sign of
// its largest component.
template<size_t N>
int exactSignOfSum(const std::array<double, N> &terms)
{
    std::array<double, N + 1> expansion{};
    size_t length = 0;
    for (double term : terms) {
        double q = term;
        size_t out = 0;
        for (size_t i = 0; i < length; ++i) {
            double sum, error;
            twoSum(q, expansion[i], sum, error);
            q = sum;
            if (error != 0.0)
                expansion[out++] = error;
        }
        if (q != 0.0)
            expansion[out++] = q;
        length = out;
    }
    if (length == 0)
        return 0;
    return expansion[length - 1] > 0.0 ? 1 : -1;
}

} // namespace

int orientation(double ax, double ay, double bx, double by, double cx, double cy)
{
    const double left = (bx - ax) * (cy - ay);
    const double right = (by - ay) * (cx - ax);
    const double det = left - right;
    const double bound = 3.3306690738754716e-16 * (std::abs(left) + std::abs(right));
    if (det > bound)
        return 1;
    if (-det > bound)
        return -1;

    // (bx-ax)(cy-ay) - (by-ay)(cx-ax), each difference exactly as hi + lo.
    double d1h, d1l, d2h, d2l, d3h, d3l, d4h, d4l;
    twoDiff(bx, ax, d1h, d1l);
    twoDiff(cy, ay, d2h, d2l);
    twoDiff(by, ay, d3h, d3l);
    twoDiff(cx, ax, d4h, d4l);
    std::array<double, 16> t{};
    size_t k = 0;
    const auto addProduct = [&](double u, double v, double sign) {
        double p, e;
        twoProduct(u, v, p, e);
        t[k++] = sign * p;
        t[k++] = sign * e;
    };
    addProduct(d1h, d2h, 1.0);
    addProduct(d1h, d2l, 1.0);
    addProduct(d1l, d2h, 1.0);
    addProduct(d1l, d2l, 1.0);
    addProduct(d3h, d4h, -1.0);
    addProduct(d3h, d4l, -1.0);
    addProduct(d3l, d4h, -1.0);
    addProduct(d3l, d4l, -1.0);
    return exactSignOfSum(t);
}

bool segmentIntersectsClosedBox(const QPointF &a, const QPointF &b, double x0, double y0, double x1, double y1)
{
    if (std::max(a.x(), b.x()) < x0 || std::min(a.x(), b.x()) > x1)
        return false;
    if (std::max(a.y(), b.y()) < y0 || std::min(a.y(), b.y()) > y1)
        return false;
    const int s0 = orientation(a.x(), a.y(), b.x(), b.y(), x0, y0);
    const int s1 = orientation(a.x(), a.y(), b.x(), b.y(), x1, y0);
    const int s2 = orientation(a.x(), a.y(), b.x(), b.y(), x1, y1);
    const int s3 = orientation(a.x(), a.y(), b.x(), b.y(), x0, y1);
    const bool allPositive = s0 > 0 && s1 > 0 && s2 > 0 && s3 > 0;
    const bool allNegative = s0 < 0 && s1 < 0 && s2 < 0 && s3 < 0;
    return !(allPositive || allNegative);
}

} // namespace patrol::exact
