#pragma once

#include <QString>

class QTranslator;

namespace patrol::studio {

// Loads the studio's translation for a language code ("es"; empty: the system locale's) from the
// embedded :/i18n into translator and installs it in the application; false where there is none
// (English, the language of the sources, has none). The translator must outlive the windows.
bool installStudioTranslation(QTranslator &translator, const QString &languageCode);

// The bundled Mesa sample project (in the source tree).
QString defaultProjectPath();

// Entry point of the `patrol-studio` executable.
int runStudio(int argc, char **argv);

} // namespace patrol::studio
