// The model JSON readers on arbitrary bytes, through the files users give them: the static model
// (`finlab fit`), the identification FOPDT model and the control FOPDT reader (`finlab fit-step`).
// Invariants: refused with a message naming the file, or accepted with usable numbers.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "identification/fopdt_model.h"
#include "identification/static_model.h"

// In fuzz_model_json_control.cpp: core/control's reader of the same files.
void fuzzControlFopdtReader(const QString& path);

namespace {

void require(bool ok)
{
    if (!ok)
        std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static QTemporaryDir dir;
    static const QString path = dir.filePath(QStringLiteral("model.json"));
    {
        QFile f(path);
        require(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        require(f.write(reinterpret_cast<const char*>(data), static_cast<qint64>(size)) == static_cast<qint64>(size));
    }

    finlab::StaticModel model;
    QString error;
    if (finlab::loadStaticModel(path, &model, &error)) {
        require(model.coefficients.size() == model.terms.size());
        require(std::isfinite(model.intercept));
        for (double c : model.coefficients)
            require(std::isfinite(c));
        (void)model.steadyState(30.0, 5.0);
        (void)model.usesB();
    } else {
        require(error.contains(path));
    }

    finlab::FopdtModel fopdt;
    error.clear();
    if (finlab::FopdtModel::load(path, &fopdt, &error))
        require(std::isfinite(fopdt.K) && std::isfinite(fopdt.tau_s) && fopdt.tau_s > 0 && std::isfinite(fopdt.L_s)
                && fopdt.L_s >= 0);
    else
        require(error.contains(path));

    fuzzControlFopdtReader(path);
    return 0;
}
