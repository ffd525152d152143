#pragma once

#include "eval/ComparisonTable.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

#include <array>
#include <optional>
#include <vector>

namespace patrol {

class Feedback;
class SweepFolder;

// One finished run, evaluated on fresh episodes: its comparison row (the `patrol evaluate` row).
struct SweepRunRow
{
    int index = 0;
    QJsonObject parameters;
    QString checkpoint;     // "best.pt" (or "checkpoint.pt" for a run without a periodic evaluation)
    ComparisonRow row;
};

// One configuration of the sweep (every parameter but the seed) over its seeds: each column of the
// paper's table (W3, W5, W10, W20, Entropy) as mean, sd, min and max over the seeds' rows.
struct SweepAggregateRow
{
    QJsonObject config;
    QString method, losLabel, init;
    int agents = 0;
    QList<int> runs;                   // manifest indices
    QList<double> seeds;
    std::array<std::optional<Spread>, ComparisonTable::kColumns> columns; // empty: n/a in every seed

    QJsonObject toJson() const;
};

// patrol sweep merge: the best checkpoint of every done run played on the spec's "evaluate"
// episodes (the same PolicyChoice and EvaluationRunner as `patrol evaluate --best`), grouped by
// configuration, in the paper's layout (LoS, Init, N, then the other crossed keys, W3..Entropy).
class SweepMerge
{
public:
    // Runs not done yet are listed in missing(); throws PatrolError when no run is done.
    static SweepMerge evaluate(const SweepFolder &sweep, Feedback *feedback = nullptr);
    // From per-run rows (tests, or merged.json's "runs"); `extraKeys` are the crossed keys shown
    // as columns besides the paper's.
    static SweepMerge fromRuns(std::vector<SweepRunRow> runs, const QStringList &extraKeys);
    // Reads toJson()'s layout back (merged.json): the runs are grouped again. Throws PatrolError
    // naming `source` and the key for a malformed file.
    static SweepMerge fromJson(const QJsonObject &object, const QString &source);
    // merged.json in a sweep folder; throws PatrolError naming the file.
    static SweepMerge read(const QString &mergedJsonPath);

    const std::vector<SweepRunRow> &runs() const { return m_runs; }
    const std::vector<SweepAggregateRow> &rows() const { return m_rows; }
    const QList<int> &missing() const { return m_missing; }

    // CSV: one column per statistic (W3_mean, W3_sd, W3_min, W3_max, ...). Markdown and LaTeX:
    // "mean ± sd [min, max]" per cell, W to 3 decimals, entropy to 2 (ComparisonTable's rounding).
    QString toCsv() const;
    QString toMarkdown() const;
    QString toLatex() const;
    QJsonObject toJson() const;
    // The table as the Markdown and the studio show it: the configuration columns, then W3..Entropy
    // as "mean ± sd [min, max]" (n/a where no seed has a value).
    QStringList tableHeader() const;
    QStringList tableCells(const SweepAggregateRow &row) const;
    const QStringList &extraKeys() const { return m_extraKeys; }
    int evaluateEpisodes() const { return m_episodes; }
    double evaluateSeed() const { return m_seed; }
    // merged.csv, merged.md, merged.tex and merged.json in `dir`, atomically.
    void write(const QString &dir) const;

private:
    QStringList configHeader(bool latex) const;
    QStringList configCells(const SweepAggregateRow &row, bool latex) const;
    bool showsMethod() const;
    std::vector<SweepRunRow> m_runs;
    std::vector<SweepAggregateRow> m_rows;
    QList<int> m_missing;
    QStringList m_extraKeys;
    int m_episodes = 0;
    double m_seed = 0;
};

} // namespace patrol
