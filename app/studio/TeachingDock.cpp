#include "TeachingDock.h"

#include "TeachingLesson.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStyle>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace patrol::studio {

TeachingDock::TeachingDock(TeachingLesson::Studio studio, QWidget *parent)
    : QDockWidget(tr("Teaching"), parent)
{
    setObjectName(QStringLiteral("TeachingDock"));
    m_lesson = new TeachingLesson(std::move(studio), this);

    auto *body = new QWidget(this);
    auto *layout = new QVBoxLayout(body);
    auto *form = new QFormLayout;
    // The choice under its label, the whole width of the narrow left dock, and sized to a short
    // name rather than the longest item (its list shows them whole).
    form->setRowWrapPolicy(QFormLayout::WrapAllRows);
    m_source = new QComboBox(body);
    m_source->setObjectName(QStringLiteral("teachingSource"));
    m_source->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_source->setMinimumContentsLength(14);
    m_source->addItem(tr("Mesa sample (Arizona, USA)"), int(TeachingLesson::Source::MesaSample));
    m_source->addItem(tr("Synthetic city (no data files)"), int(TeachingLesson::Source::SyntheticCity));
    if (!TeachingLesson::mesaAvailable())
        m_source->setCurrentIndex(1);
    m_source->setToolTip(tr("The data of the lesson: the bundled Mesa sample, or a seeded synthetic city for a class without data"));
    form->addRow(tr("&Data:"), m_source);
    layout->addLayout(form);

    m_steps = new QListWidget(body);
    m_steps->setObjectName(QStringLiteral("teachingSteps"));
    // All the steps at once, each row tall enough for its check mark: the lesson's outline.
    const int iconSide = style()->pixelMetric(QStyle::PM_SmallIconSize);
    m_steps->setIconSize(QSize(iconSide, iconSide));
    const int rowHeight = std::max(fontMetrics().height(), iconSide) + 6;
    for (const TeachingStep &s : m_lesson->steps()) {
        auto *item = new QListWidgetItem(s.title, m_steps);
        item->setSizeHint(QSize(0, rowHeight));
    }
    m_steps->setFixedHeight(rowHeight * static_cast<int>(m_lesson->steps().size()) + 2 * m_steps->frameWidth() + 2);
    m_steps->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    layout->addWidget(m_steps);

    m_explanation = new QTextBrowser(body);
    m_explanation->setObjectName(QStringLiteral("teachingExplanation"));
    m_explanation->setOpenExternalLinks(false);
    m_explanation->setMinimumHeight(160);
    layout->addWidget(m_explanation, 1);

    m_message = new QLabel(body);
    m_message->setObjectName(QStringLiteral("teachingMessage"));
    m_message->setWordWrap(true);
    layout->addWidget(m_message);

    m_perform = new QPushButton(body);
    m_perform->setObjectName(QStringLiteral("teachingPerform"));
    m_perform->setDefault(true);
    layout->addWidget(m_perform);

    auto *stepRow = new QHBoxLayout;
    m_stepBack = new QPushButton(tr("◀ Step back"), body);
    m_stepBack->setObjectName(QStringLiteral("teachingStepBack"));
    m_stepBack->setToolTip(tr("Move the shift back by one step (10 minutes)"));
    m_step = new QPushButton(tr("Step ▶"), body);
    m_step->setObjectName(QStringLiteral("teachingStep"));
    m_step->setToolTip(tr("Move the shift on by one step (10 minutes)"));
    stepRow->addWidget(m_stepBack);
    stepRow->addWidget(m_step);
    layout->addLayout(stepRow);

    auto *navigation = new QHBoxLayout;
    m_back = new QPushButton(tr("Back"), body);
    m_back->setObjectName(QStringLiteral("teachingBack"));
    m_next = new QPushButton(tr("Next"), body);
    m_next->setObjectName(QStringLiteral("teachingNext"));
    navigation->addWidget(m_back);
    navigation->addStretch(1);
    navigation->addWidget(m_next);
    layout->addLayout(navigation);
    setWidget(body);

    connect(m_source, &QComboBox::currentIndexChanged, this, [this] {
        m_lesson->setSource(static_cast<TeachingLesson::Source>(m_source->currentData().toInt()));
    });
    m_lesson->setSource(static_cast<TeachingLesson::Source>(m_source->currentData().toInt()));
    connect(m_steps, &QListWidget::currentRowChanged, m_lesson, &TeachingLesson::setCurrent);
    connect(m_lesson, &TeachingLesson::currentChanged, this, &TeachingDock::showCurrent);
    connect(m_lesson, &TeachingLesson::stepDone, this, &TeachingDock::updateStep);
    connect(m_lesson, &TeachingLesson::failed, m_message, &QLabel::setText);
    connect(m_perform, &QPushButton::clicked, this, [this] {
        m_message->clear();
        m_lesson->performCurrent();
    });
    connect(m_step, &QPushButton::clicked, m_lesson, &TeachingLesson::stepEnvironment);
    connect(m_stepBack, &QPushButton::clicked, m_lesson, &TeachingLesson::stepEnvironmentBack);
    connect(m_back, &QPushButton::clicked, m_lesson, &TeachingLesson::back);
    connect(m_next, &QPushButton::clicked, m_lesson, &TeachingLesson::next);
    for (int row = 0; row < m_steps->count(); ++row)
        updateStep(row);
    showCurrent();
}

void TeachingDock::showCurrent()
{
    const int current = m_lesson->current();
    const TeachingStep &s = m_lesson->steps()[current];
    {
        const QSignalBlocker blocker(m_steps);
        m_steps->setCurrentRow(current);
    }
    m_explanation->setHtml(QStringLiteral("<h3>%1</h3>%2").arg(s.title.toHtmlEscaped(), s.explanation));
    m_perform->setText(s.actionText);
    m_step->setVisible(s.steppable);
    m_stepBack->setVisible(s.steppable);
    m_back->setEnabled(current > 0);
    m_next->setEnabled(current + 1 < static_cast<int>(m_lesson->steps().size()));
    m_message->clear();
}

void TeachingDock::updateStep(int row)
{
    const TeachingStep &s = m_lesson->steps()[row];
    QListWidgetItem *item = m_steps->item(row);
    item->setIcon(s.done ? style()->standardIcon(QStyle::SP_DialogApplyButton) : QIcon());
    item->setToolTip(s.done ? tr("Done") : QString());
    if (s.done && row == m_lesson->current())
        m_message->setText(row + 1 < static_cast<int>(m_lesson->steps().size()) ? tr("Done. Press Next for the next step.")
                                                                                 : tr("Done. This was the last step of the lesson."));
}

} // namespace patrol::studio
