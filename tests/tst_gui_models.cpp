// The window's model view on sessions recorded by the real binary (`finlab modulate`, `finlab
// step` on the simulated rig): its basket table shows what `finlab fit --compare` prints and
// writes, the recommended basket marked; its FOPDT shows `finlab fit-step`'s K, tau, L; the
// models it saves are the files those commands write, and `finlab tune` reads them.
#include <QAction>
#include <QApplication>
#include <QSettings>
#include <QComboBox>
#include <QFont>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "identification/regressor_terms.h"
#include "identification/static_model.h"
#include "language.h"
#include "main_window.h"
#include "models/model_view.h"
#include "rig/sim/sim_rig.h"
#include "sessions/sessions_browser.h"
#include "sessions/sessions_window.h"
#include "support/analysis_sessions.h"
#include "tuning/tuning_panel.h"
#include "models/static_model_page.h"
#include "models/step_model_page.h"
#include "plot/plot_view.h"
#include "support/finlab_process.h"

using namespace finlab;
using namespace finlab::ui;
using namespace finlab::testing;

namespace {
// The rows of `finlab fit --compare`'s table: basket name -> its printed cells.
QMap<QString, QStringList> printedTable(const QString& out, const QStringList& names)
{
    QMap<QString, QStringList> rows;
    for (const QString& line : out.split('\n'))
        for (const QString& n : names)
            if (line.startsWith(n + ' ') && line.mid(16, 1) == " ")
                rows[n] = line.mid(16).split(' ', Qt::SkipEmptyParts);
    return rows;
}
}  // namespace

class TestGuiModels : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString modulated_, step_;

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        modulated_ = dir_.filePath("modulated");
        step_ = dir_.filePath("step");
        // The paper's amplitude-and-offset sweep, faster modulation so 120 s hold several periods.
        Run r = runFinlab({"modulate", "--rig", "sim", "--profile", "amplitude-offset", "--duration", "120", "--a-mod",
                           "0.02", "--b-mod", "0.01", "--out", modulated_});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = runFinlab({"step", "--rig", "sim", "--kind", "amplitude", "--from", "0", "--to", "40", "--repeats", "2",
                       "--pre", "3", "--post", "6", "--out", step_});
        QVERIFY2(r.code == 0, qPrintable(r.err));
    }

    void basketTableEqualsFinlabFit_data()
    {
        QTest::addColumn<int>("target");
        QTest::addColumn<QString>("column");
        QTest::newRow("forward") << 0 << "forward_cycle_N";
        QTest::newRow("lateral") << 1 << "lateral_cycle_N";
    }

    void basketTableEqualsFinlabFit()
    {
        QFETCH(int, target);
        QFETCH(QString, column);
        ModelView view;
        view.resize(1400, 900);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QString error;
        QVERIFY2(view.openSession(modulated_, &error), qPrintable(error));
        view.setTarget(target);
        StaticModelPage* page = view.staticPage();
        QCOMPARE(page->fileBox()->currentText(), QString("samples.csv"));
        QCOMPARE(page->targetColumn(), column);
        QTableWidget* table = page->table();
        QCOMPARE(table->rowCount(), 6);

        const QString json = dir_.filePath(column + ".json");
        const Run r = runFinlab({"fit", "--in", QDir(modulated_).filePath("samples.csv"), "--target", column, "--compare",
                                 "--json", json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QStringList names;
        for (int i = 0; i < 6; ++i) names << table->item(i, StaticModelPage::Basket)->text();
        const QMap<QString, QStringList> printed = printedTable(r.out, names);
        QCOMPARE(printed.size(), 6);
        const QJsonArray baskets = readJson(json)["baskets"].toArray();
        int shown_recommended = -1;
        for (int i = 0; i < 6; ++i) {
            // As printed: rank, MAE %, CV MAE %, +-, R2, AIC, cond(XtX), scaled.
            const QStringList cells = printed[names[i]];
            QCOMPARE(cells.size(), 8);
            const int gui_columns[8] = {StaticModelPage::Rank, StaticModelPage::Mae, StaticModelPage::CvMae,
                                        StaticModelPage::CvSe, StaticModelPage::R2, StaticModelPage::Aic,
                                        StaticModelPage::CondXtX, StaticModelPage::CondXtXScaled};
            for (int k = 0; k < 8; ++k)
                QCOMPARE(table->item(i, gui_columns[k])->text(), cells[k]);
            // The unrounded figures behind the cells are the JSON's.
            const QJsonObject b = baskets[i].toObject();
            QCOMPARE(b["basket"].toString(), names[i]);
            const std::pair<int, const char*> keys[] = {
                {StaticModelPage::Mae, "mae_percent"},     {StaticModelPage::CvMae, "cv_mae_percent"},
                {StaticModelPage::CvSe, "cv_mae_se"},      {StaticModelPage::Aic, "aic"},
                {StaticModelPage::CondX, "cond_x"},        {StaticModelPage::CondXScaled, "cond_x_scaled"},
                {StaticModelPage::CondXtX, "cond_xtx"},    {StaticModelPage::CondXtXScaled, "cond_xtx_scaled"}};
            for (auto [col, key] : keys) {
                const double shown = table->item(i, col)->data(Qt::UserRole).toDouble();
                QVERIFY2(close(shown, b[key].toDouble()),
                         qPrintable(QString("%1 %2: %3 vs %4").arg(names[i], key).arg(shown).arg(b[key].toDouble())));
            }
            if (table->item(i, StaticModelPage::Basket)->font().bold()) {
                QCOMPARE(shown_recommended, -1);
                shown_recommended = i;
                QVERIFY(!table->item(i, StaticModelPage::Mark)->text().isEmpty());
            }
        }
        const QRegularExpression rec("recommended: (.+) \\(the smallest");
        const QString cli_recommended = rec.match(r.out).captured(1);
        QVERIFY2(shown_recommended >= 0, "no basket marked");
        QCOMPARE(names[shown_recommended], cli_recommended);
        qInfo("%s: recommended %s, CV MAE %s %%", qPrintable(column), qPrintable(cli_recommended),
              qPrintable(table->item(shown_recommended, StaticModelPage::CvMae)->text()));

        // Data against the model and the residuals of the selected (recommended) basket are drawn.
        page->dataPlot()->refresh();
        page->residualPlot()->refresh();
        QCOMPARE(page->dataPlot()->series().size(), 2);
        for (qsizetype n : page->dataPlot()->drawnPointCounts()) QVERIFY(n > 100);
        QVERIFY(page->residualPlot()->drawnPointCounts().value(0) > 100);

        // Saved into the session as `finlab fit` writes it: the same recommended model.
        QString path;
        QVERIFY2(page->saveModel(&path, &error), qPrintable(error));
        QCOMPARE(QFileInfo(path).dir().absolutePath(), QDir(modulated_).absolutePath());
        const QJsonObject saved = readJson(path), cli = readJson(json);
        QCOMPARE(saved["kind"].toString(), QString("static_comparison"));
        QCOMPARE(saved["recommended_basket"].toString(), cli["recommended_basket"].toString());
        QCOMPARE(saved["baskets"].toArray().size(), 6);
        QVERIFY(close(saved["recommended"].toObject()["mae_percent"].toDouble(),
                      cli["recommended"].toObject()["mae_percent"].toDouble()));
        StaticModel model;
        QVERIFY2(loadStaticModel(path, &model, &error), qPrintable(error));
    }

    void fopdtEqualsFinlabFitStep()
    {
        ModelView view;
        view.resize(1400, 900);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QString error;
        QVERIFY2(view.openSession(step_, &error), qPrintable(error));
        StepModelPage* page = view.stepPage();
        QVERIFY2(page->hasModel(), "no FOPDT fitted on the step session");
        QCOMPARE(view.tabs()->currentWidget(), page);
        const QString json = dir_.filePath("fopdt_cli.json");
        const Run r = runFinlab({"fit-step", "--in", QDir(step_).filePath("samples.csv"), "--input", "a_deg", "--output",
                                 "forward_cycle_N", "--json", json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        qInfo("%s", qPrintable(r.out.trimmed()));
        // "FOPDT forward_cycle_N / a_deg: K 0.00932 +- 2e-05, tau 0.307 +- 0.003 s, L 0.319 +- 0.002 s; ..."
        const QRegularExpression re("K (\\S+) \\+- (\\S+), tau (\\S+) \\+- (\\S+) s, L (\\S+) \\+- (\\S+) s;");
        const QRegularExpressionMatch m = re.match(r.out);
        QVERIFY(m.hasMatch());
        QCOMPARE(page->kLabel()->text(), m.captured(1) + " ± " + m.captured(2) + " N/deg");
        QCOMPARE(page->tauLabel()->text(), m.captured(3) + " ± " + m.captured(4) + " s");
        QCOMPARE(page->lLabel()->text(), m.captured(5) + " ± " + m.captured(6) + " s");
        const QJsonObject cli = readJson(json);
        const FopdtModel& model = page->result().model;
        QVERIFY(close(model.K, cli["K"].toDouble()));
        QVERIFY(close(model.tau_s, cli["tau_s"].toDouble()));
        QVERIFY(close(model.L_s, cli["L_s"].toDouble()));
        QVERIFY(close(model.K_se, cli["K_se"].toDouble()));
        QVERIFY(close(model.tau_se, cli["tau_se"].toDouble()));
        QVERIFY(close(model.L_se, cli["L_se"].toDouble()));
        page->responsePlot()->refresh();
        QCOMPARE(page->responsePlot()->series().size(), 2);
        for (qsizetype n : page->responsePlot()->drawnPointCounts()) QVERIFY(n > 100);

        // Saved into the session in fit-step's format: `finlab tune --model` reads it.
        QString path;
        QVERIFY2(page->saveModel(&path, &error), qPrintable(error));
        const QJsonObject saved = readJson(path);
        for (const char* k : {"kind", "K", "tau_s", "L_s", "K_se", "input", "output", "steps", "rows", "offsets", "start"})
            QVERIFY2(saved.contains(k), k);
        QCOMPARE(saved["steps"].toDouble(), cli["steps"].toDouble());
        QCOMPARE(saved["rows"].toDouble(), cli["rows"].toDouble());
        const Run t = runFinlab({"tune", "--model", path, "--rule", "simc"});
        QVERIFY2(t.code == 0, qPrintable(t.err));
        QVERIFY2(t.out.contains("K " + QString::number(cli["K"].toDouble(), 'g', 4)), qPrintable(t.out));

        // "Tune this model" hands the fitted model on.
        QSignalSpy tune(&view, &ModelView::tuneRequested);
        auto* button = page->findChild<QPushButton*>("tuneFopdt");
        QVERIFY(button && button->isEnabled());
        button->click();
        QCOMPARE(tune.count(), 1);
        QVERIFY(close(tune.at(0).at(0).value<FopdtModel>().K, cli["K"].toDouble()));
    }

    // A grid sweep's results.csv: one row per held regime, so the baskets without derivative
    // terms; each row equals `finlab fit --basket` with that basket's terms.
    void sweepResultsTableEqualsFinlabFitPerBasket()
    {
        const QString plan = dir_.filePath("small.json");
        QFile f(plan);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"name": "small", "a_deg": {"from": 20, "to": 60, "step": 10},
            "b_deg": {"from": -20, "to": 20, "step": 10}, "f_Hz": {"from": 1.0, "to": 1.8, "step": 0.2}})");
        f.close();
        const QString sweep = dir_.filePath("sweep");
        const Run s = runFinlab({"sweep", "--rig", "sim", "--plan", plan, "--out", sweep, "--no-samples"});
        QVERIFY2(s.code == 0, qPrintable(s.err));
        ModelView view;
        QString error;
        QVERIFY2(view.openSession(sweep, &error), qPrintable(error));
        StaticModelPage* page = view.staticPage();
        QCOMPARE(view.tabs()->currentWidget(), page);
        QCOMPARE(page->fileBox()->currentText(), QString("results.csv"));
        QCOMPARE(page->targetColumn(), QString("forward_N"));
        QTableWidget* table = page->table();
        QCOMPARE(table->rowCount(), 4);  // {a, b}, + {a2, b2}, + {a3, b3}, + {a4, b4}
        QCOMPARE(table->item(1, StaticModelPage::Basket)->text(), QString("+ {a2, b2}"));
        for (int i = 0; i < 4; ++i) {
            const QStringList terms = termNames(page->comparison().baskets[i].terms);
            for (const QString& t : terms) QVERIFY2(!t.startsWith('d'), qPrintable(t));
            const QString json = dir_.filePath(QString("sweep%1.json").arg(i));
            const Run r = runFinlab({"fit", "--in", QDir(sweep).filePath("results.csv"), "--target", "forward_N",
                                     "--basket", terms.join(','), "--json", json});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            const QJsonObject o = readJson(json);
            for (auto [col, key] : {std::pair{int(StaticModelPage::Mae), "mae_percent"},
                                    std::pair{int(StaticModelPage::CvMae), "cv_mae_percent"},
                                    std::pair{int(StaticModelPage::R2), "r2"}, std::pair{int(StaticModelPage::Aic), "aic"},
                                    std::pair{int(StaticModelPage::CondX), "cond_x"},
                                    std::pair{int(StaticModelPage::CondXtXScaled), "cond_xtx_scaled"}})
                QVERIFY2(close(table->item(i, col)->data(Qt::UserRole).toDouble(), o[key].toDouble()),
                         qPrintable(terms.join(',') + " " + key));
            QVERIFY2(r.out.contains("MAE " + QString::number(o["mae_percent"].toDouble(), 'g', 4) + " %"), qPrintable(r.out));
        }
        qInfo("sweep results.csv: recommended %s of 4 baskets",
              qPrintable(table->item(page->recommendedRow(), StaticModelPage::Basket)->text()));
    }

    // The window: Analysis > Models…, and the sessions browser's "open in the model view".
    void theWindowOpensASessionFromTheSessionsBrowser()
    {
        QSettings settings(dir_.filePath("finlab.ini"), QSettings::IniFormat);
        settings.setValue("language", "en");
        Language language;
        MainWindow w([](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
            return std::make_unique<SimRig>(sim);
        }, &settings, &language);
        QVERIFY(w.findChild<QAction*>("modelsAction"));
        QVERIFY(!w.modelView()->isVisible());
        emit w.sessionsWindow()->browser()->openModelsRequested(step_);
        QVERIFY(w.modelView()->isVisible());
        QCOMPARE(w.modelView()->sessionDir(), QDir(step_).absolutePath());
        QVERIFY(w.modelView()->stepPage()->hasModel());
        // "Tune this model" shows the tuning panel on it.
        w.modelView()->findChild<QPushButton*>("tuneFopdt")->click();
        QVERIFY(w.tuningPanel()->isVisible());
        QVERIFY(w.tuningPanel()->hasModel());
        QVERIFY(!w.tuningPanel()->figureText("pm").isEmpty());
    }

    void aFolderWithoutDataIsRefused()
    {
        ModelView view;
        QString error;
        QVERIFY(!view.openSession(dir_.filePath("nowhere"), &error));
        QVERIFY2(error.contains("not a folder"), qPrintable(error));
        QDir(dir_.path()).mkdir("empty");
        QVERIFY(!view.openSession(dir_.filePath("empty"), &error));
        QVERIFY2(error.contains("results.csv"), qPrintable(error));
    }
};

QTEST_MAIN(TestGuiModels)
#include "tst_gui_models.moc"
