#pragma once
// A dock's form in a scroll area: it scrolls vertically when the dock is
// short, and the area is never narrower than the form's least width, so the
// form is never cut and never scrolls sideways.

#include <QScrollArea>

namespace rinscal::ui {

// content in a new scroll area (a child of parent) without a frame.
QScrollArea* formScrollArea(QWidget* content, QWidget* parent);

}  // namespace rinscal::ui
