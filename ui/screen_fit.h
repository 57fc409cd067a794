#pragma once
// Windows open at the size they were designed for, or smaller on a smaller screen: a window
// larger than its screen hides its bottom and right edges (the buttons, the status bar).
#include <QGuiApplication>
#include <QScreen>
#include <QWidget>

namespace finlab::ui {

inline void resizeWithinScreen(QWidget* window, QSize wanted)
{
    QScreen* screen = window->screen() ? window->screen() : QGuiApplication::primaryScreen();
    if (screen) {
        const QSize frame(16, 48);  // the window manager's borders and title bar
        wanted = wanted.boundedTo(screen->availableGeometry().size() - frame);
    }
    window->resize(wanted);
}

}  // namespace finlab::ui
