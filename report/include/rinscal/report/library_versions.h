#pragma once

#include <QString>

namespace rinscal::report {

// One line per library RINScal is built with (Qt at run time and built with,
// VTK, Qwt, Eigen, SQLite), for --version and the About dialog. VTK's version
// comes from the build (CMake), so naming it loads none of VTK.
QString libraryVersions();

}  // namespace rinscal::report
