#pragma once
// The child widget named `name` (its objectName) of type T; a GUI test cannot go on without it.
#include <QWidget>

namespace finlab::testing {

template <typename T>
T* child(QWidget* w, const char* name)
{
    T* c = w->findChild<T*>(name);
    if (!c)
        qFatal("no widget %s", name);
    return c;
}

}  // namespace finlab::testing
