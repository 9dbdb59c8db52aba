// The workstation window as a module of its own (librinscal_gui.so), loaded by
// rinscal only when it opens the window: the batch mode never loads VTK or
// the widgets, so its memory and start-up are the headless job's alone.

#include <QApplication>

#include "rinscal/report/language.h"
#include "rinscal/ui/window/main_window.h"

extern "C" Q_DECL_EXPORT int rinscal_gui_main(int argc, char** argv) {
  rinscal::ui::prepareApplication();
  QApplication app(argc, argv);
  // Before the first widget: tr() runs when a widget is built.
  const rinscal::report::LanguageScope language(rinscal::ui::windowLanguage());
  rinscal::ui::MainWindow window;
  window.show();
  return QApplication::exec();
}
