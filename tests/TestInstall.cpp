// `cmake --install` into a temporary prefix, the prefix moved elsewhere, then the installed
// programs run from there: the studio opens the installed sample project and builds its grid
// (offscreen, --screenshot), and `patrol bench env` reads the installed benchmark cells. Nothing
// of the source or build tree is reachable from the installed files: the rpath is $ORIGIN-relative
// and the data is found beside the executable.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include "TestPaths.h"

class TestInstall : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void installedFiles_data();
    void installedFiles();
    void rpathIsRelative_data();
    void rpathIsRelative();
    void studioOpensTheInstalledSample();
    void cliFindsItsData();
    void debianPackage();

private:
    QString run(const QString &program, const QStringList &arguments, int *exitCode, int timeoutMs = 120000) const;
    QTemporaryDir m_scratch;
    QString m_prefix;
};

QString TestInstall::run(const QString &program, const QStringList &arguments, int *exitCode, int timeoutMs) const
{
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    // A fresh settings folder: no recent files, no saved window state of another run.
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), m_scratch.filePath(QStringLiteral("config")));
    process.setProcessEnvironment(env);
    process.setWorkingDirectory(m_scratch.path()); // not the source or build tree
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(program, arguments);
    if (!process.waitForStarted(10000)) {
        *exitCode = -1;
        return QStringLiteral("%1 did not start: %2").arg(program, process.errorString());
    }
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        *exitCode = -2;
    } else {
        *exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -3;
    }
    return QString::fromLocal8Bit(process.readAll());
}

void TestInstall::initTestCase()
{
    QVERIFY(m_scratch.isValid());
    const QString staging = m_scratch.filePath(QStringLiteral("staging"));
    int code = 0;
    const QString output = run(QStringLiteral(PATROL_CMAKE_COMMAND),
                               {QStringLiteral("--install"), TestPaths::buildDir(), QStringLiteral("--prefix"), staging}, &code);
    QVERIFY2(code == 0, qPrintable(output));
    // Moved after the install: what the programs find, they find relative to themselves.
    m_prefix = m_scratch.filePath(QStringLiteral("moved/prefix"));
    QVERIFY(QDir().mkpath(m_scratch.filePath(QStringLiteral("moved"))));
    QVERIFY(QDir().rename(staging, m_prefix));
}

void TestInstall::installedFiles_data()
{
    QTest::addColumn<QString>("path");
    QTest::newRow("studio") << "bin/patrol-studio";
    QTest::newRow("cli") << "bin/patrol";
    QTest::newRow("sample project") << "share/patrolstudio/samples/mesa/mesa.patrolproj";
    QTest::newRow("sample zone") << "share/patrolstudio/samples/mesa/zone.geojson";
    QTest::newRow("sample streets") << "share/patrolstudio/samples/mesa/streets.shp";
    QTest::newRow("sample crimes") << "share/patrolstudio/samples/mesa/crimes.dbf";
    QTest::newRow("sample licence") << "share/patrolstudio/samples/mesa/copyright";
    QTest::newRow("benchmark cells") << "share/patrolstudio/samples/mesa/mesa-cells.jsonl";
    QTest::newRow("user guide") << "share/patrolstudio/README.md";
    QTest::newRow("user guide screenshot") << "share/patrolstudio/docs/screenshot-studio.png";
    QTest::newRow("desktop entry") << "share/applications/org.patrolstudio.PatrolStudio.desktop";
    QTest::newRow("metainfo") << "share/metainfo/org.patrolstudio.PatrolStudio.metainfo.xml";
    QTest::newRow("icon") << "share/icons/hicolor/scalable/apps/org.patrolstudio.PatrolStudio.svg";
}

void TestInstall::installedFiles()
{
    QFETCH(QString, path);
    QVERIFY2(QFileInfo(QDir(m_prefix).filePath(path)).isFile(), qPrintable(path));
}

void TestInstall::rpathIsRelative_data()
{
    QTest::addColumn<QString>("binary");
    QTest::newRow("studio") << "bin/patrol-studio";
    QTest::newRow("cli") << "bin/patrol";
}

void TestInstall::rpathIsRelative()
{
    QFETCH(QString, binary);
    int code = 0;
    const QString dynamic = run(QStringLiteral("readelf"), {QStringLiteral("-d"), QDir(m_prefix).filePath(binary)}, &code);
    QCOMPARE(code, 0);
    const QRegularExpressionMatch m = QRegularExpression(QStringLiteral(R"((?:RUNPATH|RPATH)\)\s+Library (?:runpath|rpath): \[([^\]]*)\])")).match(dynamic);
    QVERIFY2(m.hasMatch(), qPrintable(dynamic));
    QVERIFY2(m.captured(1).startsWith(QLatin1String("$ORIGIN/../")), qPrintable(m.captured(1)));
    QVERIFY2(!m.captured(1).contains(TestPaths::buildDir()), qPrintable(m.captured(1)));
}

void TestInstall::studioOpensTheInstalledSample()
{
    // --screenshot opens the default project (the installed sample), builds its grid and saves the
    // window once the grid is shown; an error (a missing data file) exits with 1 instead.
    const QString png = m_scratch.filePath(QStringLiteral("installed-studio.png"));
    int code = 0;
    const QString output = run(QDir(m_prefix).filePath(QStringLiteral("bin/patrol-studio")), {QStringLiteral("--screenshot"), png}, &code);
    QVERIFY2(code == 0, qPrintable(output));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(1500, 900));
}

void TestInstall::cliFindsItsData()
{
    // `patrol bench env` defaults to the installed Mesa reference cells: M = one node per line.
    QFile cells(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
    QVERIFY(cells.open(QIODevice::ReadOnly));
    int nodes = 0;
    for (const QByteArray &line : cells.readAll().split('\n'))
        nodes += line.trimmed().isEmpty() ? 0 : 1;
    int code = 0;
    const QString output = run(QDir(m_prefix).filePath(QStringLiteral("bin/patrol")),
                               {QStringLiteral("bench"), QStringLiteral("env"), QStringLiteral("--seconds"), QStringLiteral("0.2")}, &code);
    QVERIFY2(code == 0, qPrintable(output));
    QVERIFY2(output.contains(QStringLiteral("M = %1,").arg(nodes)), qPrintable(output));
}

void TestInstall::debianPackage()
{
    // CPack's .deb: the same files under /usr, and the shared libraries' packages as dependencies.
    const QString out = m_scratch.filePath(QStringLiteral("deb"));
    int code = 0;
    QString output = run(QStringLiteral(PATROL_CPACK_COMMAND), {QStringLiteral("-G"), QStringLiteral("DEB"), QStringLiteral("-B"), out,
                                                              QStringLiteral("--config"), TestPaths::buildDir(u"/CPackConfig.cmake")},
                         &code, 300000);
    QVERIFY2(code == 0, qPrintable(output));
    const QStringList debs = QDir(out).entryList({QStringLiteral("*.deb")}, QDir::Files);
    QCOMPARE(debs.size(), 1);
    const QString deb = QDir(out).filePath(debs.first());
    const QString contents = run(QStringLiteral("dpkg-deb"), {QStringLiteral("--contents"), deb}, &code);
    QCOMPARE(code, 0);
    for (const char *path : {"./usr/bin/patrol-studio", "./usr/bin/patrol", "./usr/share/patrolstudio/samples/mesa/mesa.patrolproj",
                             "./usr/share/patrolstudio/README.md",
                             "./usr/share/applications/org.patrolstudio.PatrolStudio.desktop",
                             "./usr/share/metainfo/org.patrolstudio.PatrolStudio.metainfo.xml"})
        QVERIFY2(contents.contains(QLatin1String(path)), path);
    const QString depends = run(QStringLiteral("dpkg-deb"), {QStringLiteral("--field"), deb, QStringLiteral("Depends")}, &code);
    QCOMPARE(code, 0);
    for (const char *package : {"libtorch", "libgdal", "libqt6gui6", "libqt6widgets6"})
        QVERIFY2(depends.contains(QLatin1String(package)), qPrintable(depends));
}

QTEST_GUILESS_MAIN(TestInstall)
#include "TestInstall.moc"
