# The layering rules (docs/design.md §2), checked when the build is configured:
#   app -> ui -> {device, report} -> db -> core, and
#   core without Qt; device without Qt Widgets; the batch front end without
#   the window (rinscal_ui) and VTK; the rinscal executable links neither,
#   it loads the window's module librinscal_gui.so when it opens the window.
# The include side of the same rules is tests/layers/check_includes.cmake.

# Every library target reaches through its link interface, recursively.
function(_rinscal_linked_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    if(t IN_LIST seen OR NOT TARGET ${t})
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    set(libs "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${t} LINK_LIBRARIES)
      if(direct)
        list(APPEND libs ${direct})
      endif()
    endif()
    get_target_property(iface ${t} INTERFACE_LINK_LIBRARIES)
    if(iface)
      list(APPEND libs ${iface})
    endif()
    foreach(l IN LISTS libs)
      # $<LINK_ONLY:x> and similar generator expressions wrap a plain name.
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
      list(APPEND todo ${l})
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# Fails the configuration when target reaches a library whose name matches
# one of the regular expressions given after FORBIDDEN.
function(rinscal_forbid_links target)
  cmake_parse_arguments(arg "" "" "FORBIDDEN" ${ARGN})
  if(NOT TARGET ${target})
    return()
  endif()
  _rinscal_linked_closure(${target} reached)
  foreach(lib IN LISTS reached)
    foreach(pattern IN LISTS arg_FORBIDDEN)
      if(lib MATCHES "${pattern}")
        message(FATAL_ERROR "layering: ${target} links ${lib}, which its layer must not use (cmake/RinscalLayers.cmake)")
      endif()
    endforeach()
  endforeach()
endfunction()

function(rinscal_check_layers)
  rinscal_forbid_links(rinscal_core FORBIDDEN "^Qt[56]::" "^VTK::" "^Qwt::" "^rinscal_(db|device|report|ui|batch)$")
  rinscal_forbid_links(rinscal_db FORBIDDEN "^Qt[56]::(Gui|Widgets)$" "^VTK::" "^rinscal_(device|report|ui|batch)$")
  rinscal_forbid_links(rinscal_device FORBIDDEN "^Qt[56]::(Gui|Widgets)$" "^VTK::" "^Qwt::" "^rinscal_(report|ui|batch)$")
  rinscal_forbid_links(rinscal_report FORBIDDEN "^VTK::" "^rinscal_(device|ui|batch)$")
  rinscal_forbid_links(rinscal_batch FORBIDDEN "^VTK::" "^rinscal_ui$")
  rinscal_forbid_links(rinscal_ui FORBIDDEN "^rinscal_batch$")
  # The executable loads the window's module at run time (app/main.cpp), never links it.
  rinscal_forbid_links(rinscal FORBIDDEN "^VTK::" "^rinscal_(ui|gui)$")
endfunction()
