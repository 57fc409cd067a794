#pragma once
// A dock's panel that scrolls vertically when the dock is shorter than the panel, instead of
// squeezing its controls: as wide as the panel needs (in whatever language it speaks now), as
// short as one line.
#include <QScrollArea>
#include <QScrollBar>
#include <algorithm>

namespace finlab::ui {

class DockScrollArea final : public QScrollArea {
public:
    explicit DockScrollArea(QWidget* panel, QWidget* parent = nullptr) : QScrollArea(parent)
    {
        setWidgetResizable(true);
        setFrameShape(QFrame::NoFrame);
        setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
        setWidget(panel);
    }
    QSize minimumSizeHint() const override
    {
        const QSize panel = widget()->minimumSizeHint();
        return {panel.width() + verticalScrollBar()->sizeHint().width(), std::min(panel.height(), 3 * fontMetrics().height())};
    }
    QSize sizeHint() const override
    {
        const QSize panel = widget()->sizeHint();
        return {panel.width() + verticalScrollBar()->sizeHint().width(), panel.height()};
    }
};

}  // namespace finlab::ui
