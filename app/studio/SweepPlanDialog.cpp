#include "SweepPlanDialog.h"

#include "FileDialogFolder.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QVBoxLayout>

namespace patrol::studio {

namespace {

constexpr qint64 kMaxSeed = 2147483647; // patrol train --seed reads an int
constexpr qsizetype kMaxSeeds = 1000;

} // namespace

SweepPlanDialog::SweepPlanDialog(const QString &summary, const QString &folder, QWidget *parent)
    : QDialog(parent), m_summary(summary)
{
    setObjectName(QStringLiteral("SweepPlanDialog"));
    setWindowTitle(tr("Plan Sweep"));
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("Train the Training panel's settings once per seed. The sweep runs here (Run Here in its window), with "
                                "patrol sweep run, or as a Slurm job array (patrol sweep emit-slurm)."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto *form = new QFormLayout;
    m_seeds = new QLineEdit(QStringLiteral("101, 102, 103, 104, 105"), this);
    m_seeds->setToolTip(tr("Seeds separated by commas or spaces; a-b is every seed from a to b"));
    form->addRow(tr("&Seeds:"), m_seeds);
    auto *folderRow = new QHBoxLayout;
    m_folder = new QLineEdit(QDir::toNativeSeparators(folder), this);
    auto *browse = new QPushButton(tr("&Browse…"), this);
    folderRow->addWidget(m_folder, 1);
    folderRow->addWidget(browse);
    form->addRow(tr("&Folder:"), folderRow);
    m_episodes = new QSpinBox(this);
    m_episodes->setRange(1, 100000);
    m_episodes->setValue(100);
    m_episodes->setToolTip(tr("Fresh episodes each run's best checkpoint plays when the sweep is merged"));
    form->addRow(tr("Merge &episodes:"), m_episodes);
    m_evaluateSeed = new QSpinBox(this);
    m_evaluateSeed->setRange(0, 2147483647);
    m_evaluateSeed->setValue(5000);
    m_evaluateSeed->setToolTip(tr("The seed of those episodes: choose one that no run trains with"));
    form->addRow(tr("Merge see&d:"), m_evaluateSeed);
    layout->addLayout(form);
    m_runs = new QLabel(this);
    m_runs->setWordWrap(true);
    layout->addWidget(m_runs);
    m_error = new QLabel(this);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00020"));
    layout->addWidget(m_error);
    auto *box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    box->button(QDialogButtonBox::Ok)->setText(tr("&Plan"));
    layout->addWidget(box);
    connect(box, &QDialogButtonBox::accepted, this, &SweepPlanDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &SweepPlanDialog::reject);
    connect(m_seeds, &QLineEdit::textChanged, this, &SweepPlanDialog::updateSummary);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Sweep Folder"), FileDialogFolder::start(QStringLiteral("sweep")));
        if (dir.isEmpty())
            return;
        FileDialogFolder::remember(QStringLiteral("sweep"), dir);
        m_folder->setText(QDir::toNativeSeparators(dir));
    });
    updateSummary();
}

std::optional<QList<qint64>> SweepPlanDialog::parseSeeds(const QString &text, QString *error)
{
    QList<qint64> seeds;
    const auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return std::nullopt;
    };
    static const QRegularExpression separators(QStringLiteral("[,;\\s]+"));
    static const QRegularExpression range(QStringLiteral("^(\\d+)(?:-(\\d+))?$"));
    for (const QString &part : text.split(separators, Qt::SkipEmptyParts)) {
        const QRegularExpressionMatch m = range.match(part);
        if (!m.hasMatch())
            return fail(tr("Seeds: \"%1\" is not a seed (expected whole numbers from 0 to %2, or a range a-b)").arg(part).arg(kMaxSeed));
        bool ok = false;
        const qint64 first = m.captured(1).toLongLong(&ok);
        if (!ok || first > kMaxSeed)
            return fail(tr("Seeds: %1 is past the largest seed, %2").arg(m.captured(1)).arg(kMaxSeed));
        qint64 last = first;
        if (m.hasCaptured(2)) {
            last = m.captured(2).toLongLong(&ok);
            if (!ok || last > kMaxSeed)
                return fail(tr("Seeds: %1 is past the largest seed, %2").arg(m.captured(2)).arg(kMaxSeed));
            if (last < first)
                return fail(tr("Seeds: the range %1 runs backwards").arg(part));
        }
        if (last - first + 1 + seeds.size() > kMaxSeeds)
            return fail(tr("Seeds: more than %1 seeds").arg(kMaxSeeds));
        for (qint64 s = first; s <= last; ++s) {
            if (seeds.contains(s))
                return fail(tr("Seeds: %1 is listed twice").arg(s));
            seeds << s;
        }
    }
    if (seeds.isEmpty())
        return fail(tr("Seeds: give at least one seed"));
    return seeds;
}

QList<qint64> SweepPlanDialog::seeds() const
{
    return parseSeeds(m_seeds->text(), nullptr).value_or(QList<qint64>());
}

QString SweepPlanDialog::folder() const
{
    return QDir::fromNativeSeparators(m_folder->text().trimmed());
}

int SweepPlanDialog::evaluateEpisodes() const
{
    return m_episodes->value();
}

quint64 SweepPlanDialog::evaluateSeed() const
{
    return static_cast<quint64>(m_evaluateSeed->value());
}

void SweepPlanDialog::updateSummary()
{
    QString error;
    const auto seeds = parseSeeds(m_seeds->text(), &error);
    m_runs->setText(seeds ? tr("%n run(s) of %1.", nullptr, static_cast<int>(seeds->size())).arg(m_summary) : QString());
    m_error->setText(seeds ? QString() : error);
}

void SweepPlanDialog::accept()
{
    QString error;
    if (!parseSeeds(m_seeds->text(), &error)) {
        m_error->setText(error);
        return;
    }
    if (folder().isEmpty()) {
        m_error->setText(tr("Folder: choose where the sweep goes"));
        return;
    }
    QDialog::accept();
}

} // namespace patrol::studio
