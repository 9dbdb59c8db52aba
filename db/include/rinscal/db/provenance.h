#pragma once
// Who and which program made a record, when nobody says otherwise: the
// operator and the audit trail's actor (Archive::setActor), and the software
// version a session and a report name.

#include <QString>

namespace rinscal::db {

// $USER, or "unknown" when it is unset or empty.
QString loginName();
// "0.1.0 (git revision)", as the archive records it.
QString softwareVersion();
// The compiler and build type, "GNU 12.2.0, Release".
QString softwareBuild();

}  // namespace rinscal::db
