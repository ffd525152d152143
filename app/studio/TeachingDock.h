#pragma once

#include "TeachingLesson.h"

#include <QDockWidget>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTextBrowser;

namespace patrol::studio {


// Teaching mode (Help › Teaching Mode, or patrol-studio --teach): the lesson's steps as a checklist,
// the current step's explanation, "Do it", Back / Next, and Step buttons that move the replayed
// shift on by one environment step (10 minutes) where the step shows one.
class TeachingDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit TeachingDock(TeachingLesson::Studio studio, QWidget *parent = nullptr);

    TeachingLesson *lesson() const { return m_lesson; }
    QComboBox *sourceBox() const { return m_source; }
    QListWidget *stepList() const { return m_steps; }
    QTextBrowser *explanation() const { return m_explanation; }
    QPushButton *performButton() const { return m_perform; }
    QPushButton *stepButton() const { return m_step; }
    QPushButton *stepBackButton() const { return m_stepBack; }
    QPushButton *nextButton() const { return m_next; }
    QPushButton *backButton() const { return m_back; }
    QLabel *messageLabel() const { return m_message; }

private:
    void showCurrent();
    void updateStep(int row);

    TeachingLesson *m_lesson = nullptr;
    QComboBox *m_source = nullptr;
    QListWidget *m_steps = nullptr;
    QTextBrowser *m_explanation = nullptr;
    QPushButton *m_perform = nullptr;
    QPushButton *m_stepBack = nullptr;
    QPushButton *m_step = nullptr;
    QPushButton *m_back = nullptr;
    QPushButton *m_next = nullptr;
    QLabel *m_message = nullptr;
};

} // namespace patrol::studio
