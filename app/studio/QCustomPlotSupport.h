#pragma once
// qcustomplot.h uses the signals/slots/emit/foreach keywords, which the project turns off (QT_NO_KEYWORDS):
// include it through this header, which maps them to the Q_ macros for its duration only.

#define signals Q_SIGNALS
#define slots Q_SLOTS
#define emit Q_EMIT
#define foreach Q_FOREACH
#include <qcustomplot.h>
#undef signals
#undef slots
#undef emit
#undef foreach
