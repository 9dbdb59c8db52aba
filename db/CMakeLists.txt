add_library(rinscal_db STATIC
  src/archive/archive.cpp
  src/archive/location.cpp
  src/archive/migrations.cpp
  src/archive/records.cpp
  src/archive/bundle.cpp
  src/archive/history_blob.cpp
  src/archive/dialect.cpp
  src/archive_push.cpp
  src/archive_run.cpp
  src/calibration_history.cpp
  src/provenance.cpp
  src/sha256.cpp
  src/sqlite_info.cpp
  src/unit_history.cpp
  src/fleet.cpp
  src/thermal_campaign.cpp
)
target_include_directories(rinscal_db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rinscal_db PUBLIC rinscal_core ${QT_NS}::Core ${QT_NS}::Sql)
rinscal_warnings(rinscal_db)
rinscal_qt_defaults(rinscal_db)
