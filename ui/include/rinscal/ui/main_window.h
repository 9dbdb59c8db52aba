#pragma once

#include <QMainWindow>

namespace rinscal::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

 private:
  void createMenus();
  void showAbout();
};

// One line per library RINScal is built with, for --version and the About box.
QString libraryVersions();

// Must run before QApplication is constructed: sets the OpenGL format VTK
// needs and registers the resources compiled into this static library.
void prepareApplication();

}  // namespace rinscal::ui
