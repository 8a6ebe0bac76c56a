# navbox_collect_executables(<folder> <name>...): the executables of a folder
# of the source tree and of its subfolders join the global list
# navbox_executables_<name> of each name; navbox_executables_target(<target>
# <name>) makes a build target that depends on every executable of a list.
# CI builds with them exactly what one configuration runs (tests/run_tests.sh).

function(navbox_collect_executables dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      foreach(name IN LISTS ARGN)
        set_property(GLOBAL APPEND PROPERTY navbox_executables_${name} ${target})
      endforeach()
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    navbox_collect_executables(${subdir} ${ARGN})
  endforeach()
endfunction()

function(navbox_executables_target target name)
  get_property(executables GLOBAL PROPERTY navbox_executables_${name})
  add_custom_target(${target})
  if(executables)
    add_dependencies(${target} ${executables})
  endif()
endfunction()
