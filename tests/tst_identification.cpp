// Identification against cases with known answers: least squares on exact and noisy data,
// rank-deficient baskets, the feedforward inverse, and FOPDT plants with known K, tau, L.
#include <QJsonArray>
#include <QtTest>
#include <cmath>
#include <random>

#include "identification/fopdt_fit.h"
#include "identification/static_fit.h"
#include "identification/static_inverse.h"

using namespace finlab;

namespace {

std::vector<RegressorTerm> basket(const QString& text)
{
    std::vector<RegressorTerm> t;
    QString e;
    if (!parseBasket(text, &t, &e))
        qFatal("%s", qPrintable(e));
    return t;
}

// Smooth a(t), b(t) on slightly uneven sample times, target = intercept + sum c_j term_j + noise.
StaticFitData makeData(std::size_t n, const std::vector<RegressorTerm>& terms, double intercept,
                       const std::vector<double>& c, double noise_sd, quint64 seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    std::vector<double> t(n), a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = 0.1 * i + 0.02 * std::sin(1.7 * i);
        a[i] = 35 + 15 * std::sin(0.031 * t[i]) + 5 * std::sin(0.17 * t[i]);
        b[i] = 10 * std::cos(0.023 * t[i]) + 3 * std::sin(0.11 * t[i]);
    }
    StaticFitData d;
    d.inputs = InputSeries::fromSamples(t, a, b);
    for (std::size_t i = 0; i < n; ++i) {
        double y = intercept;
        for (std::size_t j = 0; j < terms.size(); ++j)
            y += c[j] * terms[j].value(d.inputs.at(i));
        d.y.push_back(y + noise_sd * normal(rng));
    }
    return d;
}

StaticFitResult fit(const StaticFitData& d, const std::vector<RegressorTerm>& terms, int folds = 5)
{
    StaticFitOptions o;
    o.target = "y";
    o.terms = terms;
    o.cv_folds = folds;
    StaticFitResult r;
    QString e;
    if (!fitStaticModel(d, o, &r, &e))
        qFatal("%s", qPrintable(e));
    return r;
}

// Response of K e^{-Ls}/(tau s + 1) to an input that ramps from u0 to u1 between ta and tb
// (how a sampled step is read), in closed form: independent of the fitter's simulation.
double rampStepResponse(double t, double ta, double tb, double du, double K, double tau, double L)
{
    auto R = [&](double s) { return s > 0 ? s - tau * (1 - std::exp(-s / tau)) : 0.0; };
    return K * du * (R(t - ta - L) - R(t - tb - L)) / (tb - ta);
}

StepRecord stepRecord(double K, double tau, double L, double du, double offset, double h, double pre, double post,
                      double noise_sd = 0.0, quint64 seed = 1)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    StepRecord r;
    r.source = "synthetic";
    const int n_pre = int(std::lround(pre / h)), n = n_pre + int(std::lround(post / h));
    for (int i = 0; i < n; ++i) {
        const double t = 5.0 + i * h;
        r.t.push_back(t);
        r.u.push_back(i < n_pre ? 10.0 : 10.0 + du);
        const double ta = 5.0 + (n_pre - 1) * h, tb = 5.0 + n_pre * h;
        r.y.push_back(offset + rampStepResponse(t, ta, tb, du, K, tau, L) + noise_sd * normal(rng));
    }
    return r;
}

FopdtFitResult fitSteps(const std::vector<StepRecord>& records)
{
    FopdtFitResult r;
    QString e;
    if (!fitFopdt(records, {}, &r, &e))
        qFatal("%s", qPrintable(e));
    return r;
}

}  // namespace

class TestIdentification : public QObject {
    Q_OBJECT
private slots:
    void termsParseAndNormalise()
    {
        std::vector<RegressorTerm> t = basket("a, b ,a^2, ddb, da*b3, 1");
        QCOMPARE(termNames(t), QStringList({"a", "b", "a2", "ddb", "da*b3"}));
        InputDerivatives v{};
        v[0] = {2.0, 3.0, 5.0};
        v[1] = {7.0, 11.0, 13.0};
        QCOMPARE(t[2].value(v), 4.0);
        QCOMPARE(t[3].value(v), 13.0);
        QCOMPARE(t[4].value(v), 3.0 * 343.0);
        QString e;
        QVERIFY(!parseBasket("a,c", &t, &e));
        QVERIFY2(e.contains("'c'"), qPrintable(e));
        QVERIFY(!parseBasket("a,a^1", &t, &e));
        QVERIFY2(e.contains("twice"), qPrintable(e));
        QVERIFY(!parseBasket("1", &t, &e));
    }

    void derivativesAreExactForQuadraticsOnUnevenTimes()
    {
        std::vector<double> t, x, dx, ddx;
        for (int i = 0; i < 40; ++i) {
            t.push_back(0.01 * i + 0.003 * std::sin(i * 2.3));
            x.push_back(3 - 2 * t.back() + 7 * t.back() * t.back());
        }
        differentiate(t, x, &dx, &ddx);
        for (std::size_t i = 0; i < t.size(); ++i) {
            QVERIFY(std::abs(dx[i] - (-2 + 14 * t[i])) < 1e-8);
            QVERIFY(std::abs(ddx[i] - 14) < 1e-6);
        }
    }

    void exactDataIsRecoveredTo1e9()
    {
        const QStringList cases = {"a,b", "a,b,da,db,dda,ddb", "a,b,a2,b2,a3,b3", "a,b,a*b,a2*b,da*b"};
        for (const QString& text : cases) {
            const auto terms = basket(text);
            std::vector<double> c;
            for (std::size_t j = 0; j < terms.size(); ++j)
                c.push_back((j % 2 ? -1.0 : 1.0) * std::pow(0.37, double(j)) * (1 + 0.1 * j));
            const StaticFitData d = makeData(600, terms, 0.125, c, 0.0, 1);
            const StaticFitResult r = fit(d, terms);
            QCOMPARE(r.rank, int(terms.size()) + 1);
            QVERIFY2(std::abs(r.model.intercept - 0.125) < 1e-9 * 0.125, qPrintable(text));
            for (std::size_t j = 0; j < terms.size(); ++j)
                QVERIFY2(std::abs(r.model.coefficients[j] - c[j]) < 1e-9 * std::abs(c[j]),
                         qPrintable(QStringLiteral("%1: %2 = %3, not %4").arg(text, terms[j].name)
                                        .arg(r.model.coefficients[j], 0, 'g', 17).arg(c[j], 0, 'g', 17)));
            QVERIFY(r.r2 > 1 - 1e-12);
            QVERIFY(r.mae_percent < 1e-9);
        }
    }

    // Over many noise draws the truth lies within 1.96 reported standard errors about 95 % of
    // the time: the standard errors are neither optimistic nor pessimistic.
    void noisyCoefficientsLieWithinTheirStandardErrors()
    {
        const auto terms = basket("a,b,a2");
        const std::vector<double> c = {0.009, -0.02, 1e-4};
        int inside = 0, total = 0;
        for (quint64 seed = 1; seed <= 300; ++seed) {
            const StaticFitResult r = fit(makeData(150, terms, 0.2, c, 0.05, seed), terms);
            inside += std::abs(r.model.intercept - 0.2) <= 1.96 * r.intercept_se;
            ++total;
            for (std::size_t j = 0; j < terms.size(); ++j, ++total)
                inside += std::abs(r.model.coefficients[j] - c[j]) <= 1.96 * r.std_errors[j];
        }
        const double coverage = double(inside) / total;
        qInfo("static coverage of the 95 %% intervals: %.3f over %d coefficients", coverage, total);
        QVERIFY(coverage > 0.93 && coverage < 0.97);
    }

    void rankDeficientBasketIsReportedNotSolvedIntoNonsense()
    {
        // b held at 5 deg: b and db carry nothing the intercept does not.
        std::vector<double> t, a, b, y;
        for (int i = 0; i < 200; ++i) {
            t.push_back(0.01 * i);
            a.push_back(20 + 0.2 * i);
            b.push_back(5.0);
            y.push_back(0.1 + 0.009 * a.back());
        }
        StaticFitData d{InputSeries::fromSamples(t, a, b), y};
        StaticFitResult r = fit(d, basket("a,b,db"));
        QCOMPARE(r.columns, 4);
        QCOMPARE(r.rank, 2);
        QVERIFY(r.rankDeficient());
        QCOMPARE(r.model.dependent_terms, QStringList({"b", "db"}));
        QVERIFY(std::abs(r.model.coefficients[0] - 0.009) < 1e-12);
        QVERIFY(std::abs(r.model.intercept - 0.1) < 1e-10);
        QVERIFY(std::isnan(r.std_errors[1]));
        QVERIFY(!(r.cond_x < 1e12));  // X itself is singular and says so
        const QJsonObject o = r.toJson();
        QVERIFY(o["coefficients"].toObject()["b"].isNull());
        QCOMPARE(o["rank"].toInt(), 2);
        QCOMPARE(o["rank_deficient"].toBool(), true);

        // b = 2a + 1: a and b are the same regressor.
        for (int i = 0; i < 200; ++i)
            d.inputs.v[1][0][i] = 2 * a[i] + 1;
        r = fit(d, basket("a,b"));
        QCOMPARE(r.rank, 2);
        QCOMPARE(r.model.dependent_terms.size(), 1);
        QVERIFY(r.mae_percent < 1e-9);  // the independent part still fits exactly
    }

    // PAPER-TARGETS item 9: {1, a, a2, a3} with a in 10..40 has cond(X^T X) about 4e11 raw;
    // centring and scaling brings it down by many orders of magnitude.
    void conditionNumbersRawAndScaled()
    {
        std::vector<double> t, a, b, y;
        for (int i = 0; i <= 300; ++i) {
            t.push_back(i);
            a.push_back(10 + 30.0 * i / 300);
            b.push_back(0);
            y.push_back(std::sin(a.back() / 7));
        }
        const StaticFitResult r = fit({InputSeries::fromSamples(t, a, b), y}, basket("a,a2,a3"));
        qInfo("{1, a, a2, a3}, a in 10..40: cond(X) %.3g raw, %.3g scaled; cond(XtX) %.3g raw, %.3g scaled",
              r.cond_x, r.cond_x_scaled, r.cond_xtx, r.cond_xtx_scaled);
        QVERIFY(r.cond_xtx > 1e11 && r.cond_xtx < 1e12);
        QVERIFY(std::abs(r.cond_xtx - r.cond_x * r.cond_x) < 1e-9 * r.cond_xtx);
        // The solver's own columns (each term centred and scaled): 1.85e4, seven orders below raw.
        QVERIFY(r.cond_xtx_scaled > 1e4 && r.cond_xtx_scaled < 3e4);
        QVERIFY(std::abs(r.cond_xtx_scaled - r.cond_x_scaled * r.cond_x_scaled) < 1e-9 * r.cond_xtx_scaled);
    }

    void comparisonRecommendsByCrossValidatedError()
    {
        // Linear truth: extra terms fit noise, the recommendation stays with {a, b}.
        const auto lin = basket("a,b");
        StaticFitData d = makeData(1500, lin, 0.1, {0.009, 0.01}, 0.02, 7);
        BasketComparison c;
        QString e;
        QVERIFY2(compareBaskets(d, "y", paperBaskets(), 5, &c, &e), qPrintable(e));
        QCOMPARE(int(c.fits.size()), 6);
        QCOMPARE(c.recommended, 0);
        // Cubic truth: the baskets with a3 are better held-out, and one of them is recommended.
        // 2e-5 (a - 35)^3 + 0.009 a + 0.01 b + 0.1: odd about the middle of the range, which no
        // quadratic follows.
        const auto cubic = basket("a,b,a2,a3");
        d = makeData(1500, cubic, 0.1 - 2e-5 * 42875, {0.009 + 2e-5 * 3675, 0.01, -2e-5 * 105, 2e-5}, 0.002, 7);
        QVERIFY(compareBaskets(d, "y", paperBaskets(), 5, &c, &e));
        QVERIFY2(c.recommended >= 4, qPrintable(QString::number(c.recommended)));
        QVERIFY(c.fits[4].cv_mae_percent < c.fits[3].cv_mae_percent);
        const QJsonObject o = c.toJson();
        QCOMPARE(o["kind"].toString(), QString("static_comparison"));
        QCOMPARE(o["baskets"].toArray().size(), 6);
        StaticModel m;
        QVERIFY(StaticModel::fromJson(o["recommended"].toObject(), &m, &e));
        QCOMPARE(termNames(m.terms), termNames(c.baskets[c.recommended].terms));
    }

    void tooFewRowsIsRefused()
    {
        const auto terms = basket("a,b,a2");
        const StaticFitData d = makeData(7, terms, 0, {1, 1, 1}, 0, 1);
        StaticFitOptions o;
        o.target = "y";
        o.terms = terms;
        StaticFitResult r;
        QString e;
        QVERIFY(!fitStaticModel(d, o, &r, &e));
        QVERIFY2(e.contains("7 usable rows") && e.contains("at least 10"), qPrintable(e));
    }

    void staticModelJsonRoundTrip()
    {
        const auto terms = basket("a,b,da*b,a2");
        const StaticFitResult r = fit(makeData(300, terms, 0.3, {0.01, -0.2, 0.5, 1e-4}, 0.01, 3), terms);
        StaticModel m;
        QString e;
        QVERIFY2(StaticModel::fromJson(r.toJson(), &m, &e), qPrintable(e));
        InputDerivatives v{};
        v[0] = {33, 1, 0};
        v[1] = {-4, 0.5, 0};
        QCOMPARE(m.evaluate(v), r.model.evaluate(v));
        QCOMPARE(m.a_max, r.model.a_max);
    }

    void inverseGivesTheAmplitudeWithinTheRigLimits()
    {
        StaticModel m;
        m.target = "forward_cycle_N";
        m.terms = basket("a,b2");
        m.intercept = -0.02;
        m.coefficients = {0.00918, -1e-4};
        m.a_min = 10;
        m.a_max = 60;
        m.b_min = -20;
        m.b_max = 20;
        const StaticModelInverse inv(m, RigLimits{});
        FeedforwardCommand cmd;
        QString e;
        QVERIFY2(inv.amplitudeFor(0.3, 0, 1.4, &cmd, &e), qPrintable(e));
        QVERIFY(std::abs(cmd.a_deg - 0.32 / 0.00918) < 1e-9);
        QVERIFY(std::abs(cmd.force - 0.3) < 1e-12);
        QVERIFY(inv.amplitudeFor(0.2, 10, 1.4, &cmd, &e));
        QVERIFY(std::abs(cmd.a_deg - (0.2 + 0.02 + 1e-2) / 0.00918) < 1e-9);

        // Above what the largest allowed amplitude gives (60 deg at b = 0, 1.4 Hz).
        QVERIFY(!inv.amplitudeFor(0.6, 0, 1.4, &cmd, &e));
        QVERIFY2(e.contains("out of reach") && e.contains("60"), qPrintable(e));
        // a + |b| <= 60: at b = 15 the top is 45 deg.
        QVERIFY(!inv.amplitudeFor(0.45, 15, 1.4, &cmd, &e));
        QVERIFY2(e.contains("45"), qPrintable(e));
        // The speed limit a f <= 84: at 2 Hz the top is 42 deg.
        QVERIFY(!inv.amplitudeFor(0.4, 0, 2.0, &cmd, &e));
        QVERIFY2(e.contains("42"), qPrintable(e));
        // Below the fitted range (a < 10 deg).
        QVERIFY(!inv.amplitudeFor(0.0, 0, 1.4, &cmd, &e));
        QVERIFY(!inv.amplitudeFor(0.2, 25, 1.4, &cmd, &e));
        QVERIFY2(e.contains("b = 25"), qPrintable(e));
        QVERIFY(!inv.amplitudeFor(0.2, 0, 0, &cmd, &e));
        QVERIFY2(e.contains("f = 0"), qPrintable(e));
        // Without the fitted-range guard a lower force is reachable down to a = 0.
        const StaticModelInverse loose(m, RigLimits{}, false);
        QVERIFY(loose.amplitudeFor(0.0, 0, 1.4, &cmd, &e));
        QVERIFY(std::abs(cmd.a_deg - 0.02 / 0.00918) < 1e-9);
    }

    void inverseOfATurningModelTakesTheSmallestAmplitude()
    {
        StaticModel m;
        m.terms = basket("a,a2");
        m.intercept = 0;
        m.coefficients = {0.02, -2.5e-4};  // peaks at a = 40 deg, 0.4 N
        const StaticModelInverse inv(m, RigLimits{}, false);
        FeedforwardCommand cmd;
        QString e;
        QVERIFY(inv.amplitudeFor(0.3, 0, 1.0, &cmd, &e));
        QVERIFY(std::abs(cmd.a_deg - 20.0) < 1e-9);
    }

    void fopdtResponseMatchesTheClosedForm()
    {
        for (double L : {0.0, 0.05, 0.123, 0.28, 0.305}) {
            const StepRecord r = stepRecord(1.0, 0.3, L, 40.0, 0.0, 0.01, 1.0, 2.0);
            const std::vector<double> z = fopdtUnitResponse(r.t, r.u, 0.3, L);
            for (std::size_t k = 0; k < z.size(); ++k)
                QVERIFY2(std::abs(z[k] - r.y[k]) < 1e-10, qPrintable(QString("L %1 k %2").arg(L).arg(k)));
        }
        // Uneven sample times: still exact.
        StepRecord r = stepRecord(1.0, 0.2, 0.0, 1.0, 0.0, 0.01, 0.5, 1.0);
        std::vector<double> t2, u2, y2;
        for (std::size_t k = 0; k < r.t.size(); k += (k % 3) + 1) {
            t2.push_back(r.t[k]);
            u2.push_back(r.u[k]);
        }
        const auto z = fopdtUnitResponse(t2, u2, 0.2, 0.077);
        // Reference: the ramp between the two samples around the jump in the thinned series.
        std::size_t j = 1;
        while (u2[j] == u2[0]) ++j;
        for (std::size_t k = 0; k < t2.size(); ++k)
            QVERIFY(std::abs(z[k] - rampStepResponse(t2[k], t2[j - 1], t2[j], 1.0, 1.0, 0.2, 0.077)) < 1e-10);
    }

    void fopdtPlantsWithKnownParametersAreRecovered()
    {
        struct Plant { double K, tau, L, du; };
        const QList<Plant> plants = {
            {0.00912, 0.34, 0.28, 40},   // the paper's amplitude step
            {-0.866, 0.13, 0.12, -20},   // the paper's angle step: negative gain
            {2.0, 0.5, 0.05, 1},
            {1.5, 0.2, 0.123, 3},        // 12.3 samples of delay: not a multiple of the sample time
            {0.7, 1.0, 0.5, 10},
        };
        for (const Plant& p : plants) {
            const FopdtFitResult r = fitSteps({stepRecord(p.K, p.tau, p.L, p.du, 0.37, 0.01, 2.0, 6.0)});
            const FopdtModel& m = r.model;
            qInfo("K %.6g tau %.6g L %.6g -> K %.9g tau %.9g L %.9g (start K %.4g tau %.4g L %.4g), fit %.6f %%",
                  p.K, p.tau, p.L, m.K, m.tau_s, m.L_s, r.start.K, r.start.tau_s, r.start.L_s, m.fit_percent);
            QVERIFY(std::abs(m.K - p.K) < 1e-6 * std::abs(p.K));
            QVERIFY(std::abs(m.tau_s - p.tau) < 1e-6 * p.tau);
            QVERIFY(std::abs(m.L_s - p.L) < 1e-6 * p.L);
            QVERIFY(m.fit_percent > 99.999);
            QVERIFY(std::abs(r.offsets[0] - 0.37) < 1e-8);
        }
    }

    void fopdtStandardErrorsCoverTheTruth()
    {
        int inside = 0, total = 0;
        for (quint64 seed = 1; seed <= 150; ++seed) {
            const FopdtFitResult r = fitSteps({stepRecord(0.00912, 0.34, 0.28, 40, 0.0, 0.01, 1.0, 3.0, 0.02, seed)});
            const FopdtModel& m = r.model;
            inside += (std::abs(m.K - 0.00912) <= 1.96 * m.K_se) + (std::abs(m.tau_s - 0.34) <= 1.96 * m.tau_se)
                      + (std::abs(m.L_s - 0.28) <= 1.96 * m.L_se);
            total += 3;
        }
        const double coverage = double(inside) / total;
        qInfo("FOPDT coverage of the 95 %% intervals: %.3f over %d parameters", coverage, total);
        QVERIFY(coverage > 0.91 && coverage < 0.98);
    }

    void repeatsFitJointlyWithTheirOwnOffsets()
    {
        std::vector<StepRecord> records;
        for (int k = 0; k < 4; ++k)
            records.push_back(stepRecord(-0.866, 0.13, 0.12, -20, 0.5 * k, 0.01, 1.0, 2.0, 0.3, 100 + k));
        const FopdtFitResult joint = fitSteps(records);
        const FopdtFitResult single = fitSteps({records[0]});
        QCOMPARE(joint.steps, std::size_t(4));
        QCOMPARE(int(joint.offsets.size()), 4);
        for (int k = 0; k < 4; ++k)
            QVERIFY(std::abs(joint.offsets[k] - 0.5 * k) < 0.05);
        // Four repeats: about half the standard error of one.
        QVERIFY(joint.model.K_se < 0.6 * single.model.K_se && joint.model.K_se > 0.4 * single.model.K_se);
        QVERIFY(std::abs(joint.model.K + 0.866) < 3 * joint.model.K_se);
        QVERIFY(std::abs(joint.model.L_s - 0.12) < 3 * joint.model.L_se);
    }

    void severalStepsInOneRecord()
    {
        // Up at 2 s, down at 6 s, up again at 10 s: one record, one offset, every edge fitted.
        StepRecord r;
        r.source = "updown";
        const double K = 0.5, tau = 0.4, L = 0.21, h = 0.01;
        for (int i = 0; i < 1400; ++i) {
            const double t = i * h;
            r.t.push_back(t);
            r.u.push_back((i >= 200 && i < 600) || i >= 1000 ? 40.0 : 0.0);
        }
        for (double t : r.t) {
            double y = 1.0;
            for (auto [edge, du] : {std::pair{200, 40.0}, {600, -40.0}, {1000, 40.0}})
                y += rampStepResponse(t, r.t[edge - 1], r.t[edge], du, K, tau, L);
            r.y.push_back(y);
        }
        const FopdtFitResult f = fitSteps({r});
        QCOMPARE(f.steps, std::size_t(3));
        QVERIFY(std::abs(f.model.K - K) < 1e-6 && std::abs(f.model.tau_s - tau) < 1e-6 && std::abs(f.model.L_s - L) < 1e-6);
    }

    void anOutputThatNeverRespondsHasNoStandardErrorsForTauAndL()
    {
        StepRecord r = stepRecord(0.0, 0.3, 0.1, 40.0, 1.0, 0.01, 1, 2, 0.01, 5);
        const FopdtFitResult f = fitSteps({r});
        QVERIFY(std::abs(f.model.K) < 5 * f.model.K_se);  // no gain to speak of
        QVERIFY(std::isnan(f.model.tau_se) || f.model.tau_se > f.model.tau_s);
        QVERIFY(std::isnan(f.model.L_se) || f.model.L_se > f.model.L_s);
    }

    void aStaircaseIsTwoSteps()
    {
        StepRecord r;
        r.source = "stairs";
        const double K = 0.01, tau = 0.3, L = 0.15;
        for (int i = 0; i < 900; ++i) {
            const double t = i * 0.01;
            r.t.push_back(t);
            r.u.push_back(i < 200 ? 0.0 : i < 500 ? 20.0 : 40.0);
        }
        for (double t : r.t)
            r.y.push_back(rampStepResponse(t, r.t[199], r.t[200], 20, K, tau, L)
                          + rampStepResponse(t, r.t[499], r.t[500], 20, K, tau, L));
        QString why;
        QCOMPARE(int(findSteps(r, &why).size()), 2);
        const FopdtFitResult f = fitSteps({r});
        QVERIFY(std::abs(f.model.K - K) < 1e-8 && std::abs(f.model.L_s - L) < 1e-6);
    }

    void aStepThatNeverHappensIsRefused()
    {
        StepRecord r = stepRecord(1, 0.3, 0.1, 0.0, 0.0, 0.01, 1, 1);
        r.source = "flat.csv";
        FopdtFitResult f;
        QString e;
        QVERIFY(!fitFopdt({r}, {}, &f, &e));
        QVERIFY2(e.contains("flat.csv") && e.contains("never steps"), qPrintable(e));
        for (std::size_t i = 0; i < r.u.size(); ++i)
            r.u[i] = 0.01 * i;  // a ramp is not a step
        QVERIFY(!fitFopdt({r}, {}, &f, &e));
        QVERIFY2(e.contains("never steps") && e.contains("less than a quarter"), qPrintable(e));
        // A step the output does not answer: nothing to fit, rather than a gain of zero.
        StepRecord deaf = stepRecord(0.5, 0.3, 0.1, 20.0, 0.0, 0.01, 1, 1);
        deaf.source = "deaf.csv";
        std::fill(deaf.y.begin(), deaf.y.end(), 0.25);
        QVERIFY(!fitFopdt({deaf}, {}, &f, &e));
        QCOMPARE(e, QString("deaf.csv: the output does not respond to the steps: it is constant at 0.25"));
    }

    void fopdtJsonRoundTripAndKind()
    {
        FopdtModel m{0.00912, 0.34, 0.28, 1e-4, 0.01, 0.005, 93.5, "a_deg", "forward_cycle_N"};
        QJsonObject o = m.toJson();
        QCOMPARE(o["kind"].toString(), QString("fopdt"));
        FopdtModel back;
        QString e;
        QVERIFY(FopdtModel::fromJson(o, &back, &e));
        QCOMPARE(back.K, m.K);
        QCOMPARE(back.tau_se, m.tau_se);
        QCOMPARE(back.output, m.output);
        o["kind"] = "static";
        QVERIFY(!FopdtModel::fromJson(o, &back, &e));
        QVERIFY2(e.contains("static"), qPrintable(e));
        o["kind"] = "fopdt";
        o["tau_s"] = -1;
        QVERIFY(!FopdtModel::fromJson(o, &back, &e));
    }
};

QTEST_GUILESS_MAIN(TestIdentification)
#include "tst_identification.moc"
