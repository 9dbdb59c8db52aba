#pragma once
// The text columns of the two verdict tables (Archive::insertVerdictRow), in
// the order their records hold them: a verdict stored and a verdict copied
// from another archive name the same columns.

#include <QStringList>

namespace rinscal::db {

inline const QStringList kAcceptanceColumns = {QStringLiteral("limits_json"),
                                               QStringLiteral("parameters_json")};
inline const QStringList kVerificationColumns = {QStringLiteral("log_path"), QStringLiteral("log_sha256"),
                                                 QStringLiteral("result_json")};

}  // namespace rinscal::db
