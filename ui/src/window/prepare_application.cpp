#include <QVTKOpenGLNativeWidget.h>

#include <QSurfaceFormat>

#include "rinscal/ui/window/main_window.h"

// Q_INIT_RESOURCE must be called from the global namespace.
static void initResources() { Q_INIT_RESOURCE(rinscal); }

namespace rinscal::ui {

void prepareApplication() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  initResources();
}

}  // namespace rinscal::ui
