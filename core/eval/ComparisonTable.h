#pragma once

#include "env/CoverageMetrics.h"

#include <QJsonObject>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace patrol {

struct EvaluationResult;

// One row of the paper's results table (model-spec §8.3): a method from one start mode with N
// patrols, its coverage indices W3, W5, W10, W20 (rounded to 3 decimals, as printed) with the
// spread of the per-episode coverage, and the entropy as printed (2 decimals).
struct ComparisonRow
{
    QString method;                              // "VDPPO", "IPPO", "Greedy", ...
    QString losLabel;                            // first column of the paper: the LoS, or "Greedy"
    QString init;                                // "best", "random", "hybrid"
    int agents = 0;                              // N
    int episodes = 0;                            // S
    std::array<std::optional<double>, 4> w;      // ψ = 3, 5, 10, 20; empty: |Top_ψ| = 0 ("n/a")
    std::array<std::optional<Spread>, 4> spread; // per-episode fraction of Top_ψ covered
    double entropy = 0.0;                        // the paper's entropy (rounded, 0.00 for a deterministic single run)

    // The row of an evaluation (EvaluationRunner) under a method name and LoS label.
    static ComparisonRow fromEvaluation(const QString &method, const QString &losLabel, const EvaluationResult &result);
    QJsonObject toJson() const;
    // Reads toJson()'s layout back; throws PatrolError naming the key for a malformed row.
    static ComparisonRow fromJson(const QJsonObject &object);
};

// The comparison table: rows of method × start × N; columns W3, W5, W10, W20 and
// Entropy; the best value of each column marked. Exports CSV (with the spread), Markdown and LaTeX
// (the paper's layout, best in bold).
class ComparisonTable
{
public:
    static constexpr int kColumns = 5; // W3, W5, W10, W20, Entropy
    enum class Format { Csv, Markdown, Latex };

    void addRow(ComparisonRow row) { m_rows.push_back(std::move(row)); }
    const std::vector<ComparisonRow> &rows() const { return m_rows; }
    bool isEmpty() const { return m_rows.empty(); }
    // The paper's row order (model-spec §8.3): Greedy first, then the learned rows by method and
    // LoS (numeric), each by start (random, best, hybrid) and N; stable otherwise.
    void sortPaperOrder();

    // The value of a column as printed (W to 3 decimals, entropy to 2); empty for n/a.
    static std::optional<double> printedValue(const ComparisonRow &row, int column);
    // The rows that hold the largest printed value of the column (all of them on a tie). None when
    // every row is n/a or every row prints the same value (nothing stands out, e.g. the 0.00
    // entropy of greedy-best rows alone). Higher is better for every column, as in the paper.
    std::vector<int> bestRows(int column) const;
    bool isBest(int row, int column) const;
    // "mean 0.812, sd 0.105, min 0.600, max 1.000 over 100 episodes" (W columns; a tooltip).
    QString spreadText(int row, int column) const;

    // A "Method" column is shown before the paper's columns when the learned rows (not Greedy)
    // come from more than one method; the paper's table has one learned method (VDPPO).
    bool showsMethodColumn() const;

    QString toCsv() const;
    QString toMarkdown() const;
    QString toLatex() const;
    QString text(Format format) const;
    QJsonObject toJson() const;                        // {"rows": [...], "best_rows": {"W3": [...], ...}}
    static ComparisonTable fromJson(const QJsonObject &object); // reads "rows"

    // Writes the table atomically (QSaveFile); throws PatrolError naming the path.
    void write(const QString &path, Format format) const;
    // .csv, .md / .markdown, .tex; throws PatrolError for another extension.
    static Format formatForPath(const QString &path);

    static QString columnName(int column); // "W3", "W5", "W10", "W20", "Entropy"

private:
    QString cellText(int row, int column) const;
    std::vector<ComparisonRow> m_rows;
};

} // namespace patrol
