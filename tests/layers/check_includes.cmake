# The include side of the layering rules (cmake/RinscalLayers.cmake): which
# headers each layer's sources may name. Run as
#   cmake -DROOT=<source tree> -P check_includes.cmake
# and fails listing every file:line that breaks a rule.
if(NOT ROOT)
  message(FATAL_ERROR "check_includes.cmake: give -DROOT=<source tree>")
endif()

set(violations "")
# rule: folder, then regular expressions an #include line of its sources must not match.
function(check folder)
  file(GLOB_RECURSE files "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.cpp" "${ROOT}/${folder}/*.h.in")
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include")
    set(n 0)
    foreach(line IN LISTS lines)
      foreach(pattern IN LISTS ARGN)
        if(line MATCHES "${pattern}")
          file(RELATIVE_PATH rel "${ROOT}" "${f}")
          list(APPEND violations "${rel}: ${line}   (${folder}/ must not include ${pattern})")
        endif()
      endforeach()
    endforeach()
  endforeach()
  set(violations ${violations} PARENT_SCOPE)
endfunction()

set(qt "[<\"]Q[A-Za-z]+(/|>|\")" "[<\"]qwt" "[<\"]vtk" "[<\"]Qt[A-Za-z]+/")
set(widgets "[<\"]Q(Widget|Application|MainWindow|Dialog|Label|PushButton|Painter|Pdf|Font|Pixmap|Image)[A-Za-z]*>" "[<\"]QtWidgets/" "[<\"]QtGui/" "[<\"]qwt" "[<\"]vtk")
check(core ${qt} "rinscal/(db|device|report|ui)/")
check(db ${widgets} "rinscal/(device|report|ui)/")
check(device ${widgets} "rinscal/(report|ui)/")
check(report "[<\"]vtk" "rinscal/(device|ui)/")
check(app/batch "[<\"]vtk" "rinscal/ui/")
check(ui "\"(batch|jobs|options|output)\\.h\"")

if(violations)
  list(LENGTH violations count)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "layering: ${count} include(s) across the layers:\n  ${text}")
endif()
message(STATUS "layering: includes follow the layers")
