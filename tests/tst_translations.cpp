// The translations are complete: every tr() string of the GUI is in translations/*.ts and has a
// finished translation with the same placeholders, and the embedded Spanish catalogue loads.
#include <QDir>
#include <QXmlStreamReader>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

namespace {
struct Entry {
    QString context, source, translation, type;
};

QList<Entry> readTs(const QString& path, QString* error)
{
    QList<Entry> entries;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = path + ": " + f.errorString();
        return entries;
    }
    QXmlStreamReader xml(&f);
    QString context;
    Entry current;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == QLatin1String("name"))
            context = xml.readElementText();
        else if (xml.name() == QLatin1String("message"))
            current = Entry{context, {}, {}, {}};
        else if (xml.name() == QLatin1String("source"))
            current.source = xml.readElementText();
        else if (xml.name() == QLatin1String("translation")) {
            current.type = xml.attributes().value("type").toString();
            current.translation = xml.readElementText();
            entries.append(current);
        }
    }
    if (xml.hasError())
        *error = QStringLiteral("%1:%2: %3").arg(path).arg(xml.lineNumber()).arg(xml.errorString());
    return entries;
}

QStringList placeholders(const QString& s)
{
    QStringList out;
    auto it = QRegularExpression("%[0-9]").globalMatch(s);
    while (it.hasNext())
        out << it.next().captured();
    out.sort();
    return out;
}
}  // namespace

class TestTranslations : public QObject {
    Q_OBJECT
private slots:
    void catalogueIsCompleteAndFinished_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << "en";
        QTest::newRow("es") << "es";
    }
    void catalogueIsCompleteAndFinished()
    {
        QFETCH(QString, language);
        const QString ts = QStringLiteral(FINLAB_SOURCE_DIR "/translations/finlab_%1.ts").arg(language);
        // Run lupdate over the sources into a copy: a tr() string missing from the catalogue
        // comes back as a new, unfinished entry.
        QTemporaryDir dir;
        const QString copy = dir.filePath(QFileInfo(ts).fileName());
        QVERIFY(QFile::copy(ts, copy));
        QProcess lupdate;
        lupdate.start(LUPDATE_BIN, {"-no-obsolete", "-silent", FINLAB_SOURCE_DIR "/ui", "-ts", copy});
        QVERIFY(lupdate.waitForFinished(60000));
        QVERIFY2(lupdate.exitCode() == 0, lupdate.readAllStandardError().constData());

        QString error;
        const QList<Entry> before = readTs(ts, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const QList<Entry> after = readTs(copy, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QVERIFY(after.size() > 150);
        QStringList problems;
        for (const Entry& e : after) {
            if (!e.type.isEmpty())
                problems << QStringLiteral("%1 \"%2\": %3").arg(e.context, e.source, e.type);
            else if (e.translation.isEmpty())
                problems << QStringLiteral("%1 \"%2\": empty").arg(e.context, e.source);
            else if (placeholders(e.source) != placeholders(e.translation))
                problems << QStringLiteral("%1 \"%2\": placeholders differ in \"%3\"").arg(e.context, e.source, e.translation);
        }
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
        QCOMPARE(after.size(), before.size());  // and nothing obsolete was left in the file
    }

    void spanishIsEmbeddedAndTranslates()
    {
        QTranslator t;
        QVERIFY(t.load(":/i18n/finlab_es.qm"));
        QCOMPARE(t.translate("finlab::ui::RigPanel", "Connect"), QString("Conectar"));
        QCOMPARE(t.translate("finlab::ui::MainWindow", "STOP"), QString("PARAR"));
        QTranslator en;
        QVERIFY(en.load(":/i18n/finlab_en.qm"));
    }
};

QTEST_GUILESS_MAIN(TestTranslations)
#include "tst_translations.moc"
