# Warning flags for project targets only (third-party headers come in as SYSTEM).
function(rinscal_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(RINSCAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Qt code must stay Qt 6-clean (docs/design.md §8).
function(rinscal_qt_defaults target)
  target_compile_definitions(${target} PRIVATE QT_NO_KEYWORDS QT_DISABLE_DEPRECATED_BEFORE=0x050F00)
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
endfunction()
