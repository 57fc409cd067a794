#include "models/static_model_page.h"

#include <QComboBox>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QFont>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "io/json_file.h"
#include "plot/plot_view.h"

namespace finlab::ui {

namespace {
// The same figures and formats as `finlab fit --compare` prints.
QString cond(double v) { return std::isfinite(v) ? QString::number(v, 'g', 2) : QStringLiteral("inf"); }
}  // namespace

StaticModelPage::StaticModelPage(QWidget* parent) : QWidget(parent), history_(QStringList{"x", "data", "model", "residual"})
{
    setObjectName("staticModelPage");
    file_box_ = new QComboBox(this);
    file_box_->setObjectName("staticFile");
    baskets_ = new QListWidget(this);
    baskets_->setObjectName("basketList");
    updateBasketAvailability();
    baskets_->setMaximumHeight(baskets_->sizeHintForRow(0) * 6 + 8);
    folds_ = new QSpinBox(this);
    folds_->setObjectName("cvFolds");
    folds_->setRange(2, 100);
    folds_->setValue(5);
    fit_button_ = new QPushButton(this);
    fit_button_->setObjectName("fitStatic");
    save_button_ = new QPushButton(this);
    save_button_->setObjectName("saveStatic");
    save_button_->setEnabled(false);
    file_label_ = new QLabel(this);
    folds_label_ = new QLabel(this);
    baskets_label_ = new QLabel(this);
    status_ = new QLabel(this);
    status_->setObjectName("staticStatus");
    status_->setWordWrap(true);

    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setObjectName("basketTable");
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);

    data_plot_ = new PlotView(this);
    data_plot_->setObjectName("staticDataPlot");
    residual_plot_ = new PlotView(this);
    residual_plot_->setObjectName("staticResidualPlot");
    for (PlotView* p : {data_plot_, residual_plot_})
        p->setWindowSeconds(0.0);

    auto* controls = new QVBoxLayout;
    auto* form = new QFormLayout;
    form->addRow(file_label_, file_box_);
    form->addRow(folds_label_, folds_);
    controls->addLayout(form);
    controls->addWidget(baskets_label_);
    controls->addWidget(baskets_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(fit_button_);
    buttons->addWidget(save_button_);
    buttons->addStretch(1);
    controls->addLayout(buttons);
    controls->addStretch(1);
    auto* top = new QHBoxLayout;
    top->addLayout(controls, 0);
    auto* right = new QVBoxLayout;
    right->addWidget(table_, 1);
    right->addWidget(status_);
    top->addLayout(right, 1);
    auto* top_widget = new QWidget(this);
    top_widget->setLayout(top);
    auto* plots = new QSplitter(Qt::Vertical, this);
    plots->addWidget(top_widget);
    plots->addWidget(data_plot_);
    plots->addWidget(residual_plot_);
    plots->setSizes({300, 420, 260});
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(plots);

    connect(file_box_, &QComboBox::currentIndexChanged, this, [this] { updateBasketAvailability(); });
    connect(fit_button_, &QPushButton::clicked, this, [this] {
        QString e;
        fit(&e);
    });
    connect(save_button_, &QPushButton::clicked, this, [this] {
        QString path, e;
        if (saveModel(&path, &e))
            status_->setText(tr("Saved %1").arg(QDir::toNativeSeparators(path)));
        else
            status_->setText(e);
    });
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) { showBasket(row); });
    retranslate();
}

bool StaticModelPage::setSession(const QString& dir, bool lateral, QString* error)
{
    dir_ = dir;
    lateral_ = lateral;
    file_box_->clear();
    comparison_ = {};
    table_->setRowCount(0);
    save_button_->setEnabled(false);
    for (const QString& name : {QStringLiteral("results.csv"), QStringLiteral("samples.csv")})
        if (QFileInfo::exists(QDir(dir).filePath(name)))
            file_box_->addItem(name);
    if (file_box_->count() == 0) {
        *error = tr("%1: no results.csv or samples.csv to fit").arg(QDir::toNativeSeparators(dir));
        status_->setText(*error);
        return false;
    }
    updateBasketAvailability();
    return true;
}

void StaticModelPage::setLateral(bool lateral) { lateral_ = lateral; }

QString StaticModelPage::targetColumn() const
{
    const bool results = file_box_->currentText() == QLatin1String("results.csv");
    if (results)
        return lateral_ ? QStringLiteral("lateral_N") : QStringLiteral("forward_N");
    return lateral_ ? QStringLiteral("lateral_cycle_N") : QStringLiteral("forward_cycle_N");
}

std::vector<NamedBasket> StaticModelPage::availableBaskets() const
{
    // A sweep's results.csv holds one row per held regime and no time column: the derivative
    // terms have nothing to differentiate there (`finlab fit` would refuse them for want of t_s).
    const bool results = file_box_->currentText() == QLatin1String("results.csv");
    return results ? withoutDerivatives(paperBaskets()) : paperBaskets();
}

void StaticModelPage::updateBasketAvailability()
{
    baskets_->clear();
    for (const NamedBasket& b : availableBaskets()) {
        auto* item = new QListWidgetItem(b.name, baskets_);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Checked);
        item->setToolTip(termNames(b.terms).join(QStringLiteral(", ")));
    }
}

bool StaticModelPage::fit(QString* error)
{
    comparison_ = {};
    table_->setRowCount(0);
    save_button_->setEnabled(false);
    fitted_baskets_.clear();
    const std::vector<NamedBasket> all = availableBaskets();
    for (int i = 0; i < baskets_->count(); ++i)
        if (baskets_->item(i)->checkState() == Qt::Checked)
            fitted_baskets_.push_back(all[i]);
    if (fitted_baskets_.empty()) {
        *error = tr("Tick at least one basket to fit");
        status_->setText(*error);
        return false;
    }
    StaticFitColumns columns;
    columns.target = targetColumn();
    const QString path = QDir(dir_).filePath(file_box_->currentText());
    if (!loadStaticFitInput(path, columns, fitted_baskets_, &input_, error)
        || !compareBasketsOn(input_, fitted_baskets_, folds_->value(), &comparison_, error)) {
        comparison_ = {};
        status_->setText(*error);
        return false;
    }
    QString text = tr("%1 on %2 rows of %3").arg(columns.target).arg(input_.data.y.size()).arg(file_box_->currentText());
    if (input_.skipped_rows > 0)
        text += tr(" (%1 of %2 skipped: an empty cell)").arg(input_.skipped_rows).arg(input_.total_rows);
    text += QLatin1String(". ")
            + tr("MAE in percent of the target's range; CV: %1 contiguous folds. Lowest cross-validated MAE: %2; "
                 "recommended: %3 (the smallest basket within one standard error of the lowest).")
                  .arg(comparison_.fits.front().cv_folds)
                  .arg(comparison_.baskets[comparison_.lowest_cv].name, comparison_.baskets[comparison_.recommended].name);
    status_->setText(text);
    fillTable();
    save_button_->setEnabled(true);
    table_->setCurrentCell(comparison_.recommended, 0);
    showBasket(comparison_.recommended);
    return true;
}

void StaticModelPage::fillTable()
{
    const BasketComparison& c = comparison_;
    table_->setRowCount(int(c.fits.size()));
    for (int i = 0; i < int(c.fits.size()); ++i) {
        const StaticFitResult& r = c.fits[i];
        const bool recommended = i == c.recommended;
        const QString mark = recommended ? tr("★ recommended") : (i == c.lowest_cv ? tr("lowest CV MAE") : QString());
        const std::pair<QString, double> cells[ColumnCount] = {
            {c.baskets[i].name, NAN},
            {QStringLiteral("%1/%2").arg(r.rank).arg(r.columns), double(r.rank)},
            {QString::number(r.mae_percent, 'f', 2), r.mae_percent},
            {QString::number(r.cv_mae_percent, 'f', 2), r.cv_mae_percent},
            {QString::number(r.cv_mae_se, 'f', 2), r.cv_mae_se},
            {QString::number(r.r2, 'f', 4), r.r2},
            {QString::number(r.aic, 'f', 0), r.aic},
            {cond(r.cond_x), r.cond_x},
            {cond(r.cond_x_scaled), r.cond_x_scaled},
            {cond(r.cond_xtx), r.cond_xtx},
            {cond(r.cond_xtx_scaled), r.cond_xtx_scaled},
            {mark, NAN}};
        for (int col = 0; col < ColumnCount; ++col) {
            auto* item = new QTableWidgetItem(cells[col].first);
            item->setData(Qt::UserRole, cells[col].second);  // the unrounded figure
            if (col != Basket && col != Mark)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            if (recommended) {
                QFont f = item->font();
                f.setBold(true);
                item->setFont(f);
                item->setBackground(palette().color(QPalette::AlternateBase).darker(108));
            }
            table_->setItem(i, col, item);
        }
    }
}

void StaticModelPage::showBasket(int row)
{
    if (row < 0 || row >= int(comparison_.fits.size()))
        return;
    const StaticFitResult& r = comparison_.fits[row];
    history_.clear();
    for (std::size_t i = 0; i < input_.data.y.size() && i < r.residuals.size(); ++i)
        history_.append({input_.t[i], input_.data.y[i], input_.data.y[i] - r.residuals[i], r.residuals[i]});
    const QString target = input_.columns.target;
    data_plot_->setSource(&history_, "x", {{"data", tr("data")}, {"model", tr("model %1").arg(comparison_.baskets[row].name)}});
    residual_plot_->setSource(&history_, "x", {{"residual", tr("residual")}});
    const QString x_title = input_.uses_time ? tr("t (s)") : tr("row");
    data_plot_->setAxisTitles(x_title, target + QStringLiteral(" (N)"));
    residual_plot_->setAxisTitles(x_title, tr("residual (N)"));
    data_plot_->setTitle(tr("%1: data and model %2").arg(target, comparison_.baskets[row].name));
    residual_plot_->setTitle(tr("Residuals of %1").arg(comparison_.baskets[row].name));
    for (PlotView* p : {data_plot_, residual_plot_}) {
        p->invalidate();
        p->refresh();
    }
}

QString StaticModelPage::savedPath() const
{
    return QDir(dir_).filePath(lateral_ ? QStringLiteral("static_lateral.json") : QStringLiteral("static_forward.json"));
}

bool StaticModelPage::saveModel(QString* path, QString* error)
{
    if (comparison_.fits.empty()) {
        *error = tr("Fit the baskets first");
        return false;
    }
    *path = savedPath();
    return saveJsonFile(*path, comparisonFileJson(comparison_, input_), error);
}

void StaticModelPage::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    QTimer::singleShot(0, this, [this] {
        for (PlotView* p : {data_plot_, residual_plot_}) {
            p->invalidate();
            p->refresh();
        }
    });
}

void StaticModelPage::changeEvent(QEvent* e)
{
    QWidget::changeEvent(e);
    if (e->type() == QEvent::LanguageChange)
        retranslate();
}

void StaticModelPage::retranslate()
{
    file_label_->setText(tr("Data"));
    baskets_label_->setText(tr("Baskets"));
    folds_label_->setText(tr("CV folds"));
    fit_button_->setText(tr("Fit baskets"));
    save_button_->setText(tr("Save model"));
    file_box_->setToolTip(tr("The session's CSV to fit: results.csv holds one row per held regime, samples.csv every sample"));
    baskets_->setToolTip(tr("The paper's baskets of regressor terms to compare; each adds two terms to the previous one"));
    folds_->setToolTip(tr("Contiguous blocks of rows held out in turn for the cross-validated MAE"));
    fit_button_->setToolTip(tr("Fit the ticked baskets and compare them, as finlab fit --compare"));
    data_plot_->setToolTip(tr("The target column and the selected basket's model on the same rows"));
    residual_plot_->setToolTip(tr("Data minus model for the selected basket"));
    save_button_->setToolTip(tr("Writes the comparison JSON (as finlab fit --compare --json) into the session folder"));
    table_->setHorizontalHeaderLabels({tr("Basket"), tr("Rank"), tr("MAE %"), tr("CV MAE %"), tr("±"), tr("R²"), tr("AIC"),
                                       tr("cond(X)"), tr("Scaled"), tr("cond(XᵀX)"), tr("Scaled"), QString()});
    if (!comparison_.fits.empty())
        fillTable();
}

}  // namespace finlab::ui
